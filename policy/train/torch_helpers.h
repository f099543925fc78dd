// Small libtorch helpers shared by the trainer and the correction evaluation.
#ifndef FORESIGHT_POLICY_TRAIN_TORCH_HELPERS_H_
#define FORESIGHT_POLICY_TRAIN_TORCH_HELPERS_H_

#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "policy/correction/correction.h"
#include "policy/pi05/pi05_model.h"
#include "policy/train/batch_maker.h"

namespace foresight::train {

// "cpu" / "cuda" / "auto" (CUDA when available).
torch::Device PickDevice(const std::string& name);

// bf16 autocast on CUDA for the guard's lifetime (no-op when `enabled` is false).
class CudaBf16Autocast {
 public:
  explicit CudaBf16Autocast(bool enabled);
  ~CudaBf16Autocast();
  CudaBf16Autocast(const CudaBf16Autocast&) = delete;
  CudaBf16Autocast& operator=(const CudaBf16Autocast&) = delete;

 private:
  bool enabled_;
};

// Copies of host buffers as device tensors.
torch::Tensor ToTensor(const std::vector<float>& v, at::IntArrayRef shape, torch::Device device);
torch::Tensor ToTensor(const std::vector<std::int64_t>& v, at::IntArrayRef shape,
                       torch::Device device);
torch::Tensor ToBoolTensor(const std::vector<std::uint8_t>& v, at::IntArrayRef shape,
                           torch::Device device);

// The batch's time-t (or, with `future`, time-t+delta) prefix inputs.
pi05::PrefixInputs BatchPrefix(const Batch& b, const pi05::Pi05Config& cfg, torch::Device device,
                               bool future);

// Every frame (episode, t) of `episodes` in order; offsets[e] (sized to the source, -1 for
// episodes not listed) is the index of episode e's frame 0. The row layout of the caches.
std::vector<std::pair<int, int>> CacheFrames(const DemoSource& source,
                                             const std::vector<int>& episodes,
                                             std::vector<std::int64_t>* offsets);

// The unaugmented model inputs (images, masks, prompt) of frames[start, start + n) as one batch.
Batch FrameBatch(const BatchMaker& maker, const std::vector<std::pair<int, int>>& frames,
                 std::int64_t start, std::int64_t n);

// reducer(H) [N, T', D] (fp32, on `device`) of every frame of `episodes`, row
// offsets[e] + t for frame t of episode e (offsets sized to the source, -1 when not cached).
struct ReducedCache {
  torch::Tensor tokens;
  std::vector<std::int64_t> offsets;
  torch::Tensor Rows(const std::vector<SampleAlignment>& samples, bool future,
                     torch::Device device) const;
};
ReducedCache BuildReducedCache(pi05::Pi05ModelImpl& model, correction::FutureCorrectionImpl& corr,
                               const BatchMaker& maker, const DemoSource& source,
                               const std::vector<int>& episodes, int batch, torch::Device device,
                               bool autocast, bool progress);

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_TORCH_HELPERS_H_
