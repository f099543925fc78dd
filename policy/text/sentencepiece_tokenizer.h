// SentencePiece tokenizer for a user-supplied model file (PaliGemma's tokenizer.model:
// 257,152 pieces, pad 0, eos 1, bos 2, unk 3).
#ifndef FORESIGHT_POLICY_TEXT_SENTENCEPIECE_TOKENIZER_H_
#define FORESIGHT_POLICY_TEXT_SENTENCEPIECE_TOKENIZER_H_

#include <memory>
#include <string>
#include <vector>

#include "policy/text/tokenizer.h"

namespace sentencepiece {
class SentencePieceProcessor;
}  // namespace sentencepiece

namespace foresight::text {

class SentencePieceTokenizer : public Tokenizer {
 public:
  // Loads `model_path`; throws foresight::Error naming the file when it is missing or not a
  // SentencePiece model.
  explicit SentencePieceTokenizer(const std::string& model_path);
  ~SentencePieceTokenizer() override;

  std::vector<int> Encode(const std::string& text) const override;
  std::string Decode(const std::vector<int>& ids) const override;
  int vocab_size() const override;
  // The model's pad id, or 0 (openpi's padding value) when the model defines none.
  int pad_id() const override;
  int bos_id() const override;
  int eos_id() const override;
  int unk_id() const override;
  // The piece string of `id` (e.g. "▁pick"), for debugging.
  std::string Piece(int id) const;

 private:
  std::string path_;
  std::unique_ptr<sentencepiece::SentencePieceProcessor> sp_;
};

// Trains a SentencePiece model on `sentences` (for tests and small experiments) and writes
// `<model_prefix>.model` / `.vocab` with PaliGemma's conventions: special ids pad 0, eos 1,
// bos 2, unk 3; byte fallback; no normalisation, no dummy prefix, whitespace kept as is; digits
// split; "\n" as its own piece. Throws foresight::Error on failure.
void TrainSentencePiece(const std::vector<std::string>& sentences, const std::string& model_prefix,
                        int vocab_size);

}  // namespace foresight::text

#endif  // FORESIGHT_POLICY_TEXT_SENTENCEPIECE_TOKENIZER_H_
