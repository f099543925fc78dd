# foresight_text: tokenizers (SentencePiece, small word-level) and π0.5 prompt formats.
# Torch-free.
pkg_check_modules(SENTENCEPIECE REQUIRED IMPORTED_TARGET sentencepiece)
add_library(foresight_text
  prompt.cc
  tokenizer_config.cc
  sentencepiece_tokenizer.cc
  word_tokenizer.cc
)
target_link_libraries(foresight_text PUBLIC foresight_core PRIVATE PkgConfig::SENTENCEPIECE)
foresight_target_defaults(foresight_text)
foresight_app_library(foresight_text)
