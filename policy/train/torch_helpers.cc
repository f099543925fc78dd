#include "policy/train/torch_helpers.h"

#include <ATen/autocast_mode.h>
#include <torch/version.h>

#include "core/error.h"
#include "core/progress.h"

namespace foresight::train {

torch::Device PickDevice(const std::string& name) {
  if (name == "cpu") return torch::kCPU;
  if (name == "cuda") {
    FS_CHECK(torch::cuda::is_available(), "device: cuda requested but libtorch sees no CUDA device");
    return torch::kCUDA;
  }
  return torch::cuda::is_available() ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
}

// The autocast API moved to per-device-type calls in torch 2.4.
#if TORCH_VERSION_MAJOR > 2 || (TORCH_VERSION_MAJOR == 2 && TORCH_VERSION_MINOR >= 4)
#define FS_AUTOCAST_PER_DEVICE 1
#else
#define FS_AUTOCAST_PER_DEVICE 0
#endif

CudaBf16Autocast::CudaBf16Autocast(bool enabled) : enabled_(enabled) {
  if (!enabled_) return;
#if FS_AUTOCAST_PER_DEVICE
  at::autocast::set_autocast_dtype(at::kCUDA, at::kBFloat16);
  at::autocast::set_autocast_enabled(at::kCUDA, true);
#else
  at::autocast::set_autocast_gpu_dtype(at::kBFloat16);
  at::autocast::set_enabled(true);
#endif
}

CudaBf16Autocast::~CudaBf16Autocast() {
  if (!enabled_) return;
#if FS_AUTOCAST_PER_DEVICE
  at::autocast::set_autocast_enabled(at::kCUDA, false);
#else
  at::autocast::set_enabled(false);
#endif
  at::autocast::clear_cache();
}

namespace {

// A host tensor onto `device`. A CUDA upload goes through pinned memory without blocking, so the
// host does not wait for the queued kernels before it can copy the next batch (the caching host
// allocator keeps the pinned block until the copy is done).
torch::Tensor Upload(const torch::Tensor& host, torch::Device device) {
  if (!device.is_cuda()) return host.clone();
  return host.pin_memory().to(device, /*non_blocking=*/true);
}

}  // namespace

torch::Tensor ToTensor(const std::vector<float>& v, at::IntArrayRef shape, torch::Device device) {
  return Upload(torch::from_blob(const_cast<float*>(v.data()), shape, torch::kFloat32), device);
}

torch::Tensor ToTensor(const std::vector<std::int64_t>& v, at::IntArrayRef shape,
                       torch::Device device) {
  return Upload(torch::from_blob(const_cast<std::int64_t*>(v.data()), shape, torch::kInt64),
                device);
}

torch::Tensor ToBoolTensor(const std::vector<std::uint8_t>& v, at::IntArrayRef shape,
                           torch::Device device) {
  return Upload(
      torch::from_blob(const_cast<std::uint8_t*>(v.data()), shape, torch::kUInt8).to(torch::kBool),
      device);
}

pi05::PrefixInputs BatchPrefix(const Batch& b, const pi05::Pi05Config& cfg, torch::Device device,
                               bool future) {
  const int64_t B = b.size, C = cfg.num_cameras, S = cfg.vision.image_size_px;
  pi05::PrefixInputs in;
  in.images = ToTensor(future ? b.future_images : b.images, {B, C, 3, S, S}, device);
  in.image_masks = ToBoolTensor(b.image_mask, {B, C}, device);
  in.tokens = ToTensor(b.tokens, {B, cfg.max_token_len}, device);
  in.token_mask = ToBoolTensor(b.token_mask, {B, cfg.max_token_len}, device);
  return in;
}

torch::Tensor ReducedCache::Rows(const std::vector<SampleAlignment>& samples, bool future,
                                 torch::Device device) const {
  std::vector<std::int64_t> idx;
  for (const auto& s : samples) {
    const std::int64_t off = offsets.at(s.episode);
    FS_CHECK(off >= 0, "episode ", s.episode, " is not in the hidden-state cache");
    idx.push_back(off + (future ? s.future_image_t : s.image_t));
  }
  return tokens.index_select(0, ToTensor(idx, {static_cast<int64_t>(idx.size())}, device));
}

std::vector<std::pair<int, int>> CacheFrames(const DemoSource& source,
                                             const std::vector<int>& episodes,
                                             std::vector<std::int64_t>* offsets) {
  offsets->assign(source.num_episodes(), -1);
  std::vector<std::pair<int, int>> frames;
  for (int e : episodes) {
    (*offsets)[e] = static_cast<std::int64_t>(frames.size());
    for (int t = 0; t < source.episode(e).length(); ++t) frames.emplace_back(e, t);
  }
  return frames;
}

Batch FrameBatch(const BatchMaker& maker, const std::vector<std::pair<int, int>>& frames,
                 std::int64_t start, std::int64_t n) {
  const pi05::Pi05Config& cfg = maker.model_config();
  const int64_t C = cfg.num_cameras, S = cfg.vision.image_size_px, L = cfg.max_token_len;
  const size_t img = 3ul * C * S * S;
  Batch b;
  b.size = static_cast<int>(n);
  b.images.resize(n * img);
  b.image_mask.resize(n * C);
  b.tokens.resize(n * L);
  b.token_mask.resize(n * L);
  for (int64_t i = 0; i < n; ++i) {
    auto [e, t] = frames[start + i];
    maker.FrameInputs(e, t, b.images.data() + i * img, b.image_mask.data() + i * C,
                      b.tokens.data() + i * L, b.token_mask.data() + i * L);
  }
  return b;
}

ReducedCache BuildReducedCache(pi05::Pi05ModelImpl& model, correction::FutureCorrectionImpl& corr,
                               const BatchMaker& maker, const DemoSource& source,
                               const std::vector<int>& episodes, int batch, torch::Device device,
                               bool autocast, bool progress) {
  const auto& cfg = model.config();
  ReducedCache cache;
  const std::vector<std::pair<int, int>> frames = CacheFrames(source, episodes, &cache.offsets);
  std::vector<torch::Tensor> parts;
  torch::NoGradGuard no_grad;
  model.eval();
  corr.eval();
  std::unique_ptr<Progress> bar;
  if (progress) bar = std::make_unique<Progress>("cache reducer(H)", frames.size());
  for (size_t start = 0; start < frames.size(); start += batch) {
    const int64_t n = std::min<int64_t>(batch, frames.size() - start);
    const Batch b = FrameBatch(maker, frames, static_cast<int64_t>(start), n);
    CudaBf16Autocast ac(autocast && device.is_cuda());
    pi05::PrefixCache pc = model.EncodePrefix(BatchPrefix(b, cfg, device, false));
    parts.push_back(corr.token_reducer->forward(pc.hidden).to(torch::kFloat32));
    if (bar) bar->Advance(n);
  }
  cache.tokens = torch::cat(parts, 0);
  return cache;
}

}  // namespace foresight::train
