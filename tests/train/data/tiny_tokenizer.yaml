# Tokenizer for the tiny model in tests/train (vocabulary fits tiny.yaml's 64 ids).
type: word
path: tests/train/data/tiny_vocab.txt
prompt_format: plain
max_len: 8
