// A word-level tokenizer for the small π0.5 config, built from the LIBERO suites' instructions.
//
// Pre-tokenisation: letter runs are words, "\n" is a token, a number is one token when the
// vocabulary has it ("-1" and "0".."255" are always there, for the discrete-state prompt) and
// digit by digit otherwise, every other non-space character is its own token. Lookup is exact,
// then lower-cased; anything else maps to <unk>. Ids 0-3 are <pad>, <eos>, <bos>, <unk>, as in
// PaliGemma's tokenizer, so prompt code treats both tokenizers alike.
//
// Vocabulary file: one token per line, line i = id i; "<newline>" stands for "\n"; lines
// starting with "# " before the first token are comments. Rebuild the shipped one with
//   foresight tokenizer build-vocab --instructions configs/tokenizer/instructions.txt
//       --out configs/tokenizer/small_vocab.txt
#ifndef FORESIGHT_POLICY_TEXT_WORD_TOKENIZER_H_
#define FORESIGHT_POLICY_TEXT_WORD_TOKENIZER_H_

#include <string>
#include <unordered_map>
#include <vector>

#include "policy/text/tokenizer.h"

namespace foresight::text {

inline constexpr const char* kNewlineToken = "<newline>";

class WordTokenizer : public Tokenizer {
 public:
  // Builds from tokens (index = id); throws on duplicates or wrong special tokens.
  explicit WordTokenizer(std::vector<std::string> tokens, std::string source = "(in memory)");
  // Loads a vocabulary file; throws foresight::Error naming the file and line.
  static WordTokenizer Load(const std::string& path);

  std::vector<int> Encode(const std::string& text) const override;
  std::string Decode(const std::vector<int>& ids) const override;
  int vocab_size() const override { return static_cast<int>(tokens_.size()); }
  int pad_id() const override { return 0; }
  int eos_id() const override { return 1; }
  int bos_id() const override { return 2; }
  int unk_id() const override { return 3; }
  const std::vector<std::string>& tokens() const { return tokens_; }

 private:
  int Lookup(const std::string& piece) const;

  std::string source_;
  std::vector<std::string> tokens_;
  std::unordered_map<std::string, int> ids_;
};

// The pre-tokeniser's pieces of `text` ("\n" as kNewlineToken); shared by Encode and vocab
// building so the two cannot disagree.
std::vector<std::string> SplitWords(const std::string& text);

// The vocabulary for `instructions` (after openpi's cleaning): the 4 specials, <newline>,
// punctuation ", ; : . - ' ( )", the prompt words Task/State/Action, "-1" and "0".."255",
// then every distinct instruction word, sorted.
std::vector<std::string> BuildWordVocab(const std::vector<std::string>& instructions);

// Writes `tokens` as a vocabulary file with a comment header; throws on IO errors.
void WriteWordVocab(const std::string& path, const std::vector<std::string>& tokens,
                    const std::string& comment);

// Non-empty lines of a text file, trimmed (e.g. configs/tokenizer/instructions.txt).
std::vector<std::string> ReadLines(const std::string& path);

}  // namespace foresight::text

#endif  // FORESIGHT_POLICY_TEXT_WORD_TOKENIZER_H_
