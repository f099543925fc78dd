// The frozen VLM's prefix of every training frame, computed once (TrainConfig::cache_prefix).
//
// With the ViT and VLM frozen, a frame's prefix (per-layer K/V, validity, final hidden states)
// is the same at every step, so training the action expert against a cached copy gives the
// same loss as the joint forward (tested) without a VLM forward per sample. Stored in fp16 on
// the host; rows are gathered and cast back per batch.
#ifndef FORESIGHT_POLICY_TRAIN_PREFIX_CACHE_H_
#define FORESIGHT_POLICY_TRAIN_PREFIX_CACHE_H_

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "policy/pi05/pi05_model.h"
#include "policy/train/batch_maker.h"
#include "policy/train/demo_source.h"
#include "policy/train/samplers.h"

namespace foresight::train {

class PrefixFrameCache {
 public:
  PrefixFrameCache() = default;

  // Runs EncodePrefix (no grad, eval mode) over every frame of `episodes`, `batch` frames at a
  // time. keep_hidden: also keep the final hidden states (stage 1's reducer input).
  static PrefixFrameCache Build(pi05::Pi05ModelImpl& model, const BatchMaker& maker,
                                const DemoSource& source, const std::vector<int>& episodes,
                                int batch, torch::Device device, bool autocast, bool keep_hidden,
                                bool progress);

  // The prefixes (K/V and validity; no hidden states) of the samples' image frames as one
  // batch (fp32, on `device`).
  pi05::PrefixCache Rows(const std::vector<SampleAlignment>& samples, torch::Device device) const;
  // The final hidden states [B, Tp, W] (fp32) of the samples' future frames (t + delta).
  torch::Tensor FutureHidden(const std::vector<SampleAlignment>& samples,
                             torch::Device device) const;
  // The same for the samples' own (stale) image frames.
  torch::Tensor CurrentHidden(const std::vector<SampleAlignment>& samples,
                              torch::Device device) const;

  std::int64_t frames() const { return valid_.defined() ? valid_.size(0) : 0; }
  std::int64_t bytes() const;

 private:
  torch::Tensor Index(const std::vector<SampleAlignment>& samples, bool future) const;

  std::vector<torch::Tensor> k_, v_;   // per layer [N, Hkv, Tp, D] fp16
  torch::Tensor hidden_;               // [N, Tp, W] fp16 (keep_hidden only)
  torch::Tensor valid_;                // [N, Tp] bool
  torch::Tensor num_valid_;            // [N] int64
  std::vector<std::int64_t> offsets_;  // row of frame 0 per source episode, -1 when not cached
};

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_PREFIX_CACHE_H_
