// Tokenizer + prompt settings as data (configs/tokenizer/*.yaml), and the factory building them.
//
//   type: word | sentencepiece
//   path: configs/tokenizer/small_vocab.txt   # vocabulary file or SentencePiece model; relative
//                                             # paths resolve against the repository root
//   prompt_format: plain | discrete_state     # default plain (openpi pi05_libero)
//   max_len: 48                               # padded prompt length, tokens (default 200)
//   lower_case: false                         # default false (openpi keeps case)
#ifndef FORESIGHT_POLICY_TEXT_TOKENIZER_CONFIG_H_
#define FORESIGHT_POLICY_TEXT_TOKENIZER_CONFIG_H_

#include <memory>
#include <string>

#include "core/yaml_fields.h"
#include "policy/text/prompt.h"
#include "policy/text/tokenizer.h"

namespace foresight::text {

struct TokenizerConfig {
  std::string type = "word";  // "word" or "sentencepiece"
  std::string path = "configs/tokenizer/small_vocab.txt";
  PromptOptions prompt;
};

// Reads the fields above from `fields` (rejecting unknown keys); errors name file:line:field.
TokenizerConfig ParseTokenizerConfig(const YamlFields& fields);
// LoadYamlFile + ParseTokenizerConfig.
TokenizerConfig LoadTokenizerConfig(const std::string& path);

// The tokenizer a config names; throws foresight::Error naming the file on load problems.
std::unique_ptr<Tokenizer> MakeTokenizer(const TokenizerConfig& config);

}  // namespace foresight::text

#endif  // FORESIGHT_POLICY_TEXT_TOKENIZER_CONFIG_H_
