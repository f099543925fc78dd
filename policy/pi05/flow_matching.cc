#include "policy/pi05/flow_matching.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace foresight::pi05 {

std::vector<double> SampleFlowTimes(Rng& rng, int n, double alpha) {
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) {
    out[i] = std::pow(rng.Uniform(), 1.0 / alpha) * 0.999 + 0.001;
  }
  return out;
}

torch::Tensor SeededNormal(std::uint64_t seed, at::IntArrayRef shape) {
  torch::Tensor out = torch::empty(shape, torch::kFloat);
  Rng rng(seed);
  float* p = out.data_ptr<float>();
  for (int64_t i = 0; i < out.numel(); ++i) p[i] = static_cast<float>(rng.Normal());
  return out;
}

torch::Tensor TimeEmbedding(const torch::Tensor& t, int dim, double min_period, double max_period,
                            torch::ScalarType dtype) {
  FS_CHECK(dim % 2 == 0, "TimeEmbedding: dim must be even, got ", dim);
  auto opts = torch::TensorOptions().dtype(torch::kDouble).device(t.device());
  torch::Tensor fraction = torch::linspace(0.0, 1.0, dim / 2, opts);
  torch::Tensor period = min_period * torch::pow(max_period / min_period, fraction);
  torch::Tensor angle = t.to(torch::kDouble).unsqueeze(-1) * (2.0 * M_PI / period).unsqueeze(0);
  return torch::cat({angle.sin(), angle.cos()}, -1).to(dtype);
}

double RtcGuidanceWeight(double t, double max_weight) {
  const double tau = 1.0 - t;
  const double denom = tau * (1.0 - tau);
  if (denom <= 0.0) return max_weight;
  const double w = (tau * tau + (1.0 - tau) * (1.0 - tau)) / denom;
  return std::isfinite(w) ? std::min(max_weight, w) : max_weight;
}

std::vector<double> RtcPrefixWeights(int inference_delay, int execution_horizon, int chunk_len,
                                     RtcSchedule schedule) {
  int start = inference_delay;
  const int end = chunk_len - execution_horizon;
  if (end < start) start = end;
  std::vector<double> w(chunk_len, 0.0);
  for (int i = 0; i < chunk_len; ++i) {
    if (i < start) {
      w[i] = 1.0;
    } else if (i < end) {
      const double c = static_cast<double>(end - i) / static_cast<double>(end - start + 1);
      w[i] = schedule == RtcSchedule::kLinear ? c : c * std::expm1(c) / std::expm1(1.0);
    }
  }
  return w;
}

std::pair<torch::Tensor, torch::Tensor> RtcGuidedVelocity(const VelocityFn& velocity,
                                                          const torch::Tensor& x_t, double t,
                                                          const RtcGuidance& guidance) {
  torch::AutoGradMode grad_on(true);
  torch::Tensor x = x_t.detach().clone().requires_grad_(true);
  torch::Tensor v = velocity(x, t);
  torch::Tensor x0 = x - t * v;
  torch::Tensor err = (guidance.weights * (guidance.target - x0)).detach();
  torch::Tensor vjp = torch::autograd::grad({x0}, {x}, {err}, /*retain_graph=*/false)[0];
  const double w = RtcGuidanceWeight(t, guidance.max_weight);
  return {(v.detach() - w * vjp).detach(), vjp.detach()};
}

torch::Tensor EulerSample(const VelocityFn& velocity, const torch::Tensor& noise, int steps,
                          const RtcGuidance* guidance) {
  FS_CHECK(steps >= 1, "EulerSample: steps must be >= 1, got ", steps);
  const double dt = -1.0 / steps;
  torch::Tensor x = noise;
  for (int i = 0; i < steps; ++i) {
    const double t = 1.0 + i * dt;
    torch::Tensor v = guidance != nullptr ? RtcGuidedVelocity(velocity, x, t, *guidance).first
                                          : velocity(x, t);
    x = x + dt * v;
  }
  return x;
}

}  // namespace foresight::pi05
