// Training batches in model space, made deterministically from (seed, step) (torch-free).
//
// Batch `step` depends only on the seed, the step and the data, never on thread timing or on
// how many batches were made before: a resumed run sees exactly the batches an uninterrupted
// run would, and the "data-order position" of a checkpoint is just its step.
#ifndef FORESIGHT_POLICY_TRAIN_BATCH_MAKER_H_
#define FORESIGHT_POLICY_TRAIN_BATCH_MAKER_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "policy/pi05/config.h"
#include "policy/preprocess/norm_stats.h"
#include "policy/text/tokenizer_config.h"
#include "policy/train/demo_source.h"
#include "policy/train/samplers.h"
#include "policy/train/train_config.h"

namespace foresight::train {

// Row-major buffers; B = batch, C = cameras, S = image side, L = prompt length, P / A = padded
// proprio / action widths, H = chunk length, K = max committed-prefix length.
struct Batch {
  std::int64_t step = 0;
  int size = 0;
  std::vector<float> images;             // B x C x 3 x S x S, [-1, 1]
  std::vector<std::uint8_t> image_mask;  // B x C
  std::vector<std::int64_t> tokens;      // B x L
  std::vector<std::uint8_t> token_mask;  // B x L
  std::vector<float> state;              // B x P normalised proprio at state_t
  std::vector<float> actions;            // B x H x A normalised targets
  std::vector<float> step_mask;          // B x H
  // Correction only.
  std::vector<float> future_images;       // B x C x 3 x S x S at t + delta (not augmented)
  std::vector<float> committed;           // B x K x A normalised a_t .. a_{t+delta-1}
  std::vector<std::uint8_t> committed_mask;  // B x K
  // B x P normalised proprio at the image frame t: the correction module's input (stage 1's
  // `state` moves to t + delta under future_state).
  std::vector<float> module_state;
  std::vector<float> delta;               // B, control steps
  std::vector<SampleAlignment> samples;   // B
};

// State ("state", 8-D proprio) and action ("actions", 7-D) statistics of the given episodes.
preprocess::NormStatsSet ComputeDemoNormStats(const DemoSource& source,
                                              const std::vector<int>& episodes);

class BatchMaker {
 public:
  // `episodes`: the indices of `source` to sample from. `need_images` false skips the image
  // buffers (stage 2 with cached hidden states).
  BatchMaker(const DemoSource& source, std::vector<int> episodes, const TrainConfig& cfg,
             const pi05::Pi05Config& model, const preprocess::NormStatsSet& stats,
             const text::TokenizerConfig& tokenizer, bool need_images = true);

  Batch Make(std::int64_t step) const;
  // One sample's alignment for `step`, slot i (exposed for tests).
  SampleAlignment Draw(std::int64_t step, int i) const;

  // One frame's model inputs without augmentation (hidden-state caches, evaluation): images
  // [C x 3 x S x S], image_mask [C], tokens and token_mask [L]. `episode` must be one of this
  // maker's episodes.
  void FrameInputs(int episode, int t, float* images, std::uint8_t* image_mask,
                   std::int64_t* tokens, std::uint8_t* token_mask) const;

  int image_size() const { return model_.vision.image_size_px; }
  const pi05::Pi05Config& model_config() const { return model_; }

 private:
  void Fill(const SampleAlignment& s, int slot, Rng& rng, Batch& b) const;

  const DemoSource& source_;
  std::vector<int> episodes_;
  TrainConfig cfg_;
  pi05::Pi05Config model_;
  preprocess::NormStats state_stats_, action_stats_;
  FrameSampler sampler_;
  bool need_images_;
  std::map<std::string, text::TokenizedPrompt> prompts_;  // by instruction, made up front
};

// The model-space (normalised, padded) action / state vectors.
std::vector<float> ActionToModel(const Action& a, const preprocess::NormStats& stats, int dims);
std::vector<float> StateToModel(const Proprio& q, const preprocess::NormStats& stats, int dims);

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_BATCH_MAKER_H_
