// The preprocessing seam between raw observations and model-space tensors (torch-free).
//
// Pi05Policy needs three things from outside the model: image conversion, prompt tokenisation
// and state/action normalisation. These interfaces keep the policy independent of how they are
// done; the built-in versions below are deliberately simple (policy/preprocess and policy/text
// provide the faithful ones: resize-with-pad, SentencePiece, openpi quantile normalisation).
#ifndef FORESIGHT_POLICY_PI05_INPUT_PROCESSING_H_
#define FORESIGHT_POLICY_PI05_INPUT_PROCESSING_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/types.h"

namespace foresight::pi05 {

class ImageTransform {
 public:
  virtual ~ImageTransform() = default;
  // RGB image -> CHW floats in [-1, 1] of size 3 * size_px * size_px.
  virtual std::vector<float> ToModel(const ImageU8& image, int size_px) const = 0;
};

struct TokenizedPrompt {
  std::vector<std::int64_t> ids;  // max_len ids, padding id 0
  std::vector<bool> mask;         // true for real tokens
};

class PromptTokenizer {
 public:
  virtual ~PromptTokenizer() = default;
  virtual TokenizedPrompt Tokenize(const std::string& prompt, int max_len) const = 0;
};

// Environment units <-> model space. Model-space vectors have the model's padded width; extra
// dimensions are 0 on the way in and ignored on the way out.
class Normalizer {
 public:
  virtual ~Normalizer() = default;
  virtual std::vector<double> StateToModel(const Proprio& state, int padded_dim) const = 0;
  virtual std::vector<double> ActionToModel(const Action& action, int padded_dim) const = 0;
  virtual Action ActionFromModel(const double* model_action) const = 0;
};

// Bilinear resize to size_px x size_px (aspect not preserved), then x / 127.5 - 1.
class SimpleImageTransform : public ImageTransform {
 public:
  std::vector<float> ToModel(const ImageU8& image, int size_px) const override;
};

// BOS (2), then one token per UTF-8 byte: id = 3 + byte % (vocab_size - 3); pad with 0.
class ByteTokenizer : public PromptTokenizer {
 public:
  explicit ByteTokenizer(int vocab_size) : vocab_size_(vocab_size) {}
  TokenizedPrompt Tokenize(const std::string& prompt, int max_len) const override;

 private:
  int vocab_size_;
};

// Identity normalisation (zero padding).
class IdentityNormalizer : public Normalizer {
 public:
  std::vector<double> StateToModel(const Proprio& state, int padded_dim) const override;
  std::vector<double> ActionToModel(const Action& action, int padded_dim) const override;
  Action ActionFromModel(const double* model_action) const override;
};

struct InputProcessing {
  std::shared_ptr<const ImageTransform> image;
  std::shared_ptr<const PromptTokenizer> tokenizer;
  std::shared_ptr<const Normalizer> normalizer;
};

// The built-in simple versions above.
InputProcessing SimpleInputProcessing(int vocab_size);

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_INPUT_PROCESSING_H_
