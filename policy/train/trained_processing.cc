#include "policy/train/trained_processing.h"

#include "policy/preprocess/camera_input.h"
#include "policy/text/prompt.h"

namespace foresight::train {

namespace {

class PadResizeTransform : public pi05::ImageTransform {
 public:
  std::vector<float> ToModel(const ImageU8& image, int size_px) const override {
    return preprocess::PrepareCamera(image, size_px).chw;
  }
};

class TextTokenizer : public pi05::PromptTokenizer {
 public:
  explicit TextTokenizer(const text::TokenizerConfig& cfg)
      : tok_(text::MakeTokenizer(cfg)), opts_(cfg.prompt) {}
  pi05::TokenizedPrompt Tokenize(const std::string& prompt, int max_len) const override {
    text::PromptOptions o = opts_;
    o.max_len = max_len;
    text::TokenizedPrompt p = text::TokenizePrompt(*tok_, prompt, {}, o);
    pi05::TokenizedPrompt out;
    for (size_t i = 0; i < p.ids.size(); ++i) {
      out.ids.push_back(p.ids[i]);
      out.mask.push_back(p.mask[i] != 0);
    }
    return out;
  }

 private:
  std::unique_ptr<text::Tokenizer> tok_;
  text::PromptOptions opts_;
};

class QuantileNormalizer : public pi05::Normalizer {
 public:
  explicit QuantileNormalizer(const preprocess::NormStatsSet& s)
      : state_(preprocess::GetStats(s, "state")), actions_(preprocess::GetStats(s, "actions")) {}
  std::vector<double> StateToModel(const Proprio& q, int padded_dim) const override {
    std::vector<float> x(q.begin(), q.end());
    auto y = preprocess::PadTo(preprocess::Normalize(x, state_, kMode), padded_dim);
    return {y.begin(), y.end()};
  }
  std::vector<double> ActionToModel(const Action& a, int padded_dim) const override {
    std::vector<float> x(a.begin(), a.end());
    auto y = preprocess::PadTo(preprocess::Normalize(x, actions_, kMode), padded_dim);
    return {y.begin(), y.end()};
  }
  Action ActionFromModel(const double* model_action) const override {
    std::vector<float> x(model_action, model_action + 7);
    auto y = preprocess::Unnormalize(x, actions_, kMode);
    Action a;
    for (int i = 0; i < 7; ++i) a[i] = y[i];
    return a;
  }

 private:
  static constexpr preprocess::NormMode kMode = preprocess::NormMode::kQuantile;
  preprocess::NormStats state_, actions_;
};

}  // namespace

pi05::InputProcessing MakeTrainedInputProcessing(const preprocess::NormStatsSet& stats,
                                                 const text::TokenizerConfig& tokenizer) {
  pi05::InputProcessing p;
  p.image = std::make_shared<PadResizeTransform>();
  p.tokenizer = std::make_shared<TextTokenizer>(tokenizer);
  p.normalizer = std::make_shared<QuantileNormalizer>(stats);
  return p;
}

}  // namespace foresight::train
