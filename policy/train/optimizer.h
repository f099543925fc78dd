// The trainer's optimizer: AdamW, global-norm gradient clipping and an EMA of the weights, behind
// one interface with two implementations (optim.flat selects):
//
// - TorchAdamW (default): torch::optim::AdamW, torch::nn::utils::clip_grad_norm_ and a
//   per-tensor EMA, as every shipped checkpoint was trained.
// - FlatAdamW (optim.flat: true): the trainable parameters and their gradients become views of
//   one contiguous buffer each, so a step is a handful of kernels over that buffer whatever the
//   parameter count, and the clipping never reads the norm back to the host. Meant for the GPU,
//   where the per-tensor loops cost about 14 launches a tensor (163 tensors in the small model) and
//   a host sync a step: part of the fixed per-step work that bound the batch-64 runs
//   (results/perf/train_data.md). On the CPU the two cost the same (bench/micro/
//   train_step_bench.cc); on the GPU it is still to be measured, hence not the default.
//
// Both apply the same update (decoupled weight decay on every trainable tensor), so a run gives
// the same weights either way up to float rounding.
#ifndef FORESIGHT_POLICY_TRAIN_OPTIMIZER_H_
#define FORESIGHT_POLICY_TRAIN_OPTIMIZER_H_

#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

#include "policy/train/train_config.h"

namespace foresight::train {

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual void ZeroGrad() = 0;
  // Scales the gradients so their global L2 norm is at most max_norm (<= 0: no clipping) and
  // returns the norm before scaling, as a 0-dim tensor (on the device for FlatAdamW: no sync).
  virtual torch::Tensor ClipGradNorm(double max_norm) = 0;
  virtual void Step(double lr) = 0;
  // ema = decay * ema + (1 - decay) * weights.
  virtual void UpdateEma(double decay) = 0;
  // Exchanges the weights with the EMA (twice restores them); Rebind() first if the modules
  // were moved since.
  virtual void SwapEma() = 0;
  // After something replaced the parameters' storage (Module::load, Module::to across
  // devices): re-attaches them, keeping their current values. No-op for TorchAdamW.
  virtual void Rebind() = 0;
  // State (moments, step count, EMA) into / out of `ar`; Load names `path` in its errors and
  // refuses a state saved by the other implementation.
  virtual void Save(torch::serialize::OutputArchive& ar) const = 0;
  virtual void Load(torch::serialize::InputArchive& ar, const std::string& path) = 0;
};

// `params`: the trainable tensors (requires_grad), all float32 on one device.
std::unique_ptr<Optimizer> MakeOptimizer(const OptimConfig& cfg, std::vector<torch::Tensor> params);

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_OPTIMIZER_H_
