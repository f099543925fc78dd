#include "policy/train/prefix_cache.h"

#include <memory>
#include <utility>

#include "core/error.h"
#include "core/progress.h"
#include "policy/train/torch_helpers.h"

namespace foresight::train {

PrefixFrameCache PrefixFrameCache::Build(pi05::Pi05ModelImpl& model, const BatchMaker& maker,
                                         const DemoSource& source, const std::vector<int>& episodes,
                                         int batch, torch::Device device, bool autocast,
                                         bool keep_hidden, bool progress) {
  FS_CHECK(batch > 0, "PrefixFrameCache: batch must be > 0");
  const auto& cfg = model.config();
  PrefixFrameCache cache;
  const std::vector<std::pair<int, int>> frames = CacheFrames(source, episodes, &cache.offsets_);
  const auto n_frames = static_cast<std::int64_t>(frames.size());
  FS_CHECK(n_frames > 0, "PrefixFrameCache: no frames to cache");
  torch::NoGradGuard no_grad;
  const bool was_training = model.is_training();
  model.eval();
  std::unique_ptr<Progress> bar;
  if (progress) bar = std::make_unique<Progress>("cache prefix", n_frames);
  for (int64_t start = 0; start < n_frames; start += batch) {
    const int64_t n = std::min<int64_t>(batch, n_frames - start);
    const Batch b = FrameBatch(maker, frames, start, n);
    pi05::PrefixCache pc;
    {
      CudaBf16Autocast ac(autocast && device.is_cuda());
      pc = model.EncodePrefix(BatchPrefix(b, cfg, device, false));
    }
    if (start == 0) {
      // Preallocated, so the cache never exists twice in memory (no concatenation).
      auto host = [&](const torch::Tensor& like, torch::ScalarType type) {
        std::vector<int64_t> shape(like.sizes().begin(), like.sizes().end());
        shape[0] = n_frames;
        return torch::empty(shape, torch::TensorOptions().dtype(type));
      };
      for (const auto& kv : pc.kv) {
        cache.k_.push_back(host(kv.k, torch::kHalf));
        cache.v_.push_back(host(kv.v, torch::kHalf));
      }
      if (keep_hidden) cache.hidden_ = host(pc.hidden, torch::kHalf);
      cache.valid_ = host(pc.valid, torch::kBool);
      cache.num_valid_ = host(pc.num_valid, torch::kLong);
    }
    auto put = [&](torch::Tensor& dst, const torch::Tensor& src) {
      dst.narrow(0, start, n).copy_(src.to(torch::kCPU).to(dst.scalar_type()));
    };
    for (size_t l = 0; l < pc.kv.size(); ++l) {
      put(cache.k_[l], pc.kv[l].k);
      put(cache.v_[l], pc.kv[l].v);
    }
    if (keep_hidden) put(cache.hidden_, pc.hidden);
    put(cache.valid_, pc.valid);
    put(cache.num_valid_, pc.num_valid);
    if (bar) bar->Advance(n);
  }
  if (bar) bar->Finish();
  if (was_training) model.train();
  return cache;
}

torch::Tensor PrefixFrameCache::Index(const std::vector<SampleAlignment>& samples,
                                      bool future) const {
  std::vector<std::int64_t> idx;
  idx.reserve(samples.size());
  for (const auto& s : samples) {
    const std::int64_t off = offsets_.at(s.episode);
    FS_CHECK(off >= 0, "episode ", s.episode, " is not in the prefix cache");
    const int t = future ? s.future_image_t : s.image_t;
    FS_CHECK(t >= 0, "sample of episode ", s.episode, " has no ", future ? "future " : "",
             "image frame");
    idx.push_back(off + t);
  }
  return ToTensor(idx, {static_cast<int64_t>(idx.size())}, torch::kCPU);
}

pi05::PrefixCache PrefixFrameCache::Rows(const std::vector<SampleAlignment>& samples,
                                         torch::Device device) const {
  const torch::Tensor idx = Index(samples, false);
  auto rows = [&](const torch::Tensor& t, torch::ScalarType type) {
    return t.index_select(0, idx).to(device).to(type);
  };
  pi05::PrefixCache pc;
  for (size_t l = 0; l < k_.size(); ++l)
    pc.kv.push_back({rows(k_[l], torch::kFloat), rows(v_[l], torch::kFloat)});
  pc.valid = rows(valid_, torch::kBool);
  pc.num_valid = rows(num_valid_, torch::kLong);
  return pc;
}

torch::Tensor PrefixFrameCache::FutureHidden(const std::vector<SampleAlignment>& samples,
                                             torch::Device device) const {
  FS_CHECK(hidden_.defined(), "PrefixFrameCache: built without hidden states");
  return hidden_.index_select(0, Index(samples, true)).to(device).to(torch::kFloat);
}

torch::Tensor PrefixFrameCache::CurrentHidden(const std::vector<SampleAlignment>& samples,
                                              torch::Device device) const {
  FS_CHECK(hidden_.defined(), "PrefixFrameCache: built without hidden states");
  return hidden_.index_select(0, Index(samples, false)).to(device).to(torch::kFloat);
}

std::int64_t PrefixFrameCache::bytes() const {
  std::int64_t b = 0;
  auto add = [&b](const torch::Tensor& t) {
    if (t.defined()) b += t.numel() * static_cast<std::int64_t>(t.element_size());
  };
  for (const auto& t : k_) add(t);
  for (const auto& t : v_) add(t);
  add(hidden_);
  add(valid_);
  add(num_valid_);
  return b;
}

}  // namespace foresight::train
