# The small π0.5 config's tokenizer: word-level, vocabulary built from the 40 LIBERO
# instructions (rebuild: foresight tokenizer build-vocab). The longest instruction is 21 tokens
# with BOS and "\n"; the discrete-state prompt adds about 20 for an 8-D state.
type: word
path: configs/tokenizer/small_vocab.txt
prompt_format: plain
max_len: 48
