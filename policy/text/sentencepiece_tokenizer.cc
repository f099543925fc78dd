#include "policy/text/sentencepiece_tokenizer.h"

#include <sentencepiece_processor.h>
#include <sentencepiece_trainer.h>

#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "core/error.h"

namespace foresight::text {

SentencePieceTokenizer::SentencePieceTokenizer(const std::string& model_path)
    : path_(model_path), sp_(std::make_unique<sentencepiece::SentencePieceProcessor>()) {
  FS_CHECK(std::filesystem::is_regular_file(model_path), model_path,
           ": SentencePiece model not found");
  const auto status = sp_->Load(model_path);
  FS_CHECK(status.ok(), model_path, ": cannot load SentencePiece model: ", status.ToString());
  FS_CHECK(sp_->GetPieceSize() > 0, model_path, ": SentencePiece model has no pieces");
}

SentencePieceTokenizer::~SentencePieceTokenizer() = default;

std::vector<int> SentencePieceTokenizer::Encode(const std::string& text) const {
  std::vector<int> ids;
  const auto status = sp_->Encode(text, &ids);
  FS_CHECK(status.ok(), path_, ": cannot encode '", text, "': ", status.ToString());
  return ids;
}

std::string SentencePieceTokenizer::Decode(const std::vector<int>& ids) const {
  std::vector<int> kept;
  for (int id : ids) {
    FS_CHECK(id >= 0 && id < vocab_size(), path_, ": token id ", id, " outside [0, ", vocab_size(),
             ")");
    if (id != pad_id() && id != bos_id() && id != eos_id()) kept.push_back(id);
  }
  std::string text;
  const auto status = sp_->Decode(kept, &text);
  FS_CHECK(status.ok(), path_, ": cannot decode: ", status.ToString());
  return text;
}

int SentencePieceTokenizer::vocab_size() const { return sp_->GetPieceSize(); }
int SentencePieceTokenizer::pad_id() const { return sp_->pad_id() >= 0 ? sp_->pad_id() : 0; }
int SentencePieceTokenizer::bos_id() const { return sp_->bos_id(); }
int SentencePieceTokenizer::eos_id() const { return sp_->eos_id(); }
int SentencePieceTokenizer::unk_id() const { return sp_->unk_id(); }

std::string SentencePieceTokenizer::Piece(int id) const {
  FS_CHECK(id >= 0 && id < vocab_size(), path_, ": token id ", id, " out of range");
  return sp_->IdToPiece(id);
}

void TrainSentencePiece(const std::vector<std::string>& sentences, const std::string& model_prefix,
                        int vocab_size) {
  const std::string input = model_prefix + ".train.txt";
  {
    std::ofstream out(input);
    FS_CHECK(out.good(), input, ": cannot write training text");
    for (const std::string& s : sentences) out << s << "\n";
  }
  const std::unordered_map<std::string, std::string> args = {
      {"input", input},
      {"model_prefix", model_prefix},
      {"vocab_size", std::to_string(vocab_size)},
      {"model_type", "bpe"},
      {"pad_id", "0"},
      {"eos_id", "1"},
      {"bos_id", "2"},
      {"unk_id", "3"},
      {"byte_fallback", "true"},
      {"normalization_rule_name", "identity"},
      {"user_defined_symbols", "\n"},
      {"add_dummy_prefix", "false"},
      {"remove_extra_whitespaces", "false"},
      {"split_digits", "true"},
      {"hard_vocab_limit", "false"},
      {"minloglevel", "2"},
      {"num_threads", "1"},
  };
  const auto status = sentencepiece::SentencePieceTrainer::Train(args);
  std::filesystem::remove(input);
  FS_CHECK(status.ok(), model_prefix, ": SentencePiece training failed: ", status.ToString());
}

}  // namespace foresight::text
