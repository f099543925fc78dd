// The text tokenizer interface the π0.5 prompt builder uses (torch-free).
#ifndef FORESIGHT_POLICY_TEXT_TOKENIZER_H_
#define FORESIGHT_POLICY_TEXT_TOKENIZER_H_

#include <string>
#include <vector>

namespace foresight::text {

class Tokenizer {
 public:
  virtual ~Tokenizer() = default;
  // Token ids of `text`, without BOS/EOS (the prompt builder adds BOS as openpi does).
  virtual std::vector<int> Encode(const std::string& text) const = 0;
  // Text of `ids`; pad, BOS and EOS are skipped. Throws foresight::Error on an id outside
  // [0, vocab_size()).
  virtual std::string Decode(const std::vector<int>& ids) const = 0;
  virtual int vocab_size() const = 0;
  virtual int pad_id() const = 0;
  virtual int bos_id() const = 0;
  virtual int eos_id() const = 0;
  virtual int unk_id() const = 0;
};

}  // namespace foresight::text

#endif  // FORESIGHT_POLICY_TEXT_TOKENIZER_H_
