// Flow matching for pi0.5 (reference section 3.7): t = 1 is noise, t = 0 is data.
// Training: t ~ Beta(1.5, 1) * 0.999 + 0.001, x_t = t * eps + (1 - t) * a, target u = eps - a.
// Sampling: Euler steps x <- x + dt * v with dt = -1 / steps from t = 1 down to 1 / steps,
// optionally with Real-Time Chunking guidance (reference section 5).
#ifndef FORESIGHT_POLICY_PI05_FLOW_MATCHING_H_
#define FORESIGHT_POLICY_PI05_FLOW_MATCHING_H_

#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "core/rng.h"

namespace foresight::pi05 {

// Beta(alpha, 1) by inverse CDF (u^(1/alpha)), scaled to [0.001, 1): deterministic from rng.
std::vector<double> SampleFlowTimes(Rng& rng, int n, double alpha = 1.5);

// Standard-normal tensor of `shape` (fp32, CPU) from core Rng: same seed, same noise on every
// platform and libtorch version.
torch::Tensor SeededNormal(std::uint64_t seed, at::IntArrayRef shape);

// sin/cos embedding of t [B] -> [B, dim]: dim/2 sines then dim/2 cosines, periods
// min_period * (max_period / min_period)^f for f = linspace(0, 1, dim/2); angle = 2 pi t / period.
// Computed in fp64, returned in `dtype`.
torch::Tensor TimeEmbedding(const torch::Tensor& t, int dim, double min_period, double max_period,
                            torch::ScalarType dtype);

// RTC's guidance weight min(beta, (tau^2 + (1-tau)^2) / (tau (1-tau))) with tau = 1 - t
// (symmetric, so the openpi convention gives the same number); beta at the singular ends.
double RtcGuidanceWeight(double t, double max_weight);

enum class RtcSchedule { kLinear, kExp };

// RTC soft-mask weights over chunk indices (Kinetix get_prefix_weights(start=d, end=H-s, H)):
// 1 for i < d, decaying on [d, H-s), 0 from H-s on.
std::vector<double> RtcPrefixWeights(int inference_delay, int execution_horizon, int chunk_len,
                                     RtcSchedule schedule);

// v(x_t, t) for the current prefix; x_t [B, H, A], returns [B, H, A].
using VelocityFn = std::function<torch::Tensor(const torch::Tensor& x_t, double t)>;

// RTC inputs in model space: target [B, H, A] and weights [B, H, A] (0 on padded action dims).
struct RtcGuidance {
  torch::Tensor target;
  torch::Tensor weights;
  double max_weight = 5.0;
};

// One guided velocity: v_guided = v - w(t) * J^T e, with x0_hat = x_t - t v,
// e = W * (target - x0_hat) and J = d x0_hat / d x_t (one VJP through `velocity`). Needs grad
// mode and non-inference tensors. Returns (v_guided, J^T e), both detached.
std::pair<torch::Tensor, torch::Tensor> RtcGuidedVelocity(const VelocityFn& velocity,
                                                          const torch::Tensor& x_t, double t,
                                                          const RtcGuidance& guidance);

// Integrates from noise (t = 1) to t = 0 with `steps` Euler steps. With guidance, each step
// uses RtcGuidedVelocity (grad is enabled for that step only).
torch::Tensor EulerSample(const VelocityFn& velocity, const torch::Tensor& noise, int steps,
                          const RtcGuidance* guidance);

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_FLOW_MATCHING_H_
