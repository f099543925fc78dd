# foresight_text: tokenizers (SentencePiece, small word-level) and π0.5 prompt formats.
# Torch-free.
pkg_check_modules(SENTENCEPIECE REQUIRED IMPORTED_TARGET sentencepiece)
add_library(foresight_text
  prompt.cc
  tokenizer_config.cc
  sentencepiece_tokenizer.cc
  word_tokenizer.cc
)
# libsentencepiece exports copies of protobuf internals; when it is loaded before libprotobuf
# (as libtorch's onnx_proto needs it), protobuf's static init resolves into those copies and
# crashes before main(). Naming libprotobuf first puts it ahead in the loader's search order.
find_library(FORESIGHT_PROTOBUF_LIB NAMES protobuf)
if(FORESIGHT_PROTOBUF_LIB)
  target_link_libraries(foresight_text PRIVATE "-Wl,--push-state,--no-as-needed"
                        ${FORESIGHT_PROTOBUF_LIB} "-Wl,--pop-state")
endif()
target_link_libraries(foresight_text PUBLIC foresight_core PRIVATE PkgConfig::SENTENCEPIECE)
foresight_target_defaults(foresight_text)
foresight_app_library(foresight_text)
