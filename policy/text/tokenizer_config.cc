#include "policy/text/tokenizer_config.h"

#include "core/paths.h"
#include "policy/text/sentencepiece_tokenizer.h"
#include "policy/text/word_tokenizer.h"

namespace foresight::text {

TokenizerConfig ParseTokenizerConfig(const YamlFields& fields) {
  fields.RejectUnknown({"type", "path", "prompt_format", "max_len", "lower_case"});
  TokenizerConfig c;
  c.type = fields.Get<std::string>("type");
  FS_CHECK(c.type == "word" || c.type == "sentencepiece", fields.Where("type"), ": '", c.type,
           "' is not a tokenizer type (expected word or sentencepiece)");
  c.path = fields.Get<std::string>("path");
  const std::string format = fields.Get<std::string>("prompt_format", "plain");
  try {
    c.prompt.format = ParsePromptFormat(format);
  } catch (const Error& e) {
    throw Error(StrCat(fields.Where("prompt_format"), ": ", e.what()));
  }
  c.prompt.max_len = fields.Get<int>("max_len", c.prompt.max_len);
  FS_CHECK(c.prompt.max_len > 0, fields.Where("max_len"), ": must be positive, got ",
           c.prompt.max_len);
  c.prompt.lower_case = fields.Get<bool>("lower_case", c.prompt.lower_case);
  return c;
}

TokenizerConfig LoadTokenizerConfig(const std::string& path) {
  return ParseTokenizerConfig(YamlFields(LoadYamlFile(path), path));
}

std::unique_ptr<Tokenizer> MakeTokenizer(const TokenizerConfig& config) {
  const std::string path = RepoPath(config.path);
  if (config.type == "sentencepiece") return std::make_unique<SentencePieceTokenizer>(path);
  FS_CHECK(config.type == "word", "unknown tokenizer type '", config.type, "'");
  return std::make_unique<WordTokenizer>(WordTokenizer::Load(path));
}

}  // namespace foresight::text
