# The real π0.5 tokenizer: PaliGemma's SentencePiece model (user-supplied, e.g. from
# gs://big_vision/paligemma_tokenizer.model), openpi's pi05_libero prompt (no state) padded
# to 200 tokens. For pi05_base/droid or LeRobot fine-tunes use prompt_format: discrete_state.
type: sentencepiece
path: data/paligemma_tokenizer.model
prompt_format: plain
max_len: 200
