#include "policy/engine/optimized_engine.h"

#include <sstream>

#include "core/error.h"
#include "policy/engine/cpu_threads.h"
#include "policy/engine/stages.h"
#include "policy/engine/unrolled_expert.h"
#include "policy/pi05/attention.h"

namespace foresight::engine {
namespace {

// Copies src into the static buffer buf, (re)allocating buf on src's first use or when its shape
// or dtype changes. A buffer that already is src is left alone (the stages hand their own
// outputs on).
void Stage(torch::Tensor& buf, const torch::Tensor& src, const torch::Device& device) {
  if (buf.defined() && buf.is_same(src)) return;
  if (!buf.defined() || buf.sizes() != src.sizes() || buf.scalar_type() != src.scalar_type()) {
    buf = torch::empty(src.sizes(), src.options().device(device));
  }
  buf.copy_(src);
}

// What a graph's addresses and shapes depend on: re-capture when any of it changes.
std::string Key(std::initializer_list<torch::Tensor> tensors, int extra = 0) {
  std::ostringstream s;
  for (const auto& t : tensors) {
    if (!t.defined()) continue;
    s << t.data_ptr() << ':' << t.sizes() << ':' << t.scalar_type() << ';';
  }
  s << extra;
  return s.str();
}

std::string KeyOf(const std::vector<torch::Tensor>& tensors, int extra = 0) {
  std::string s;
  for (const auto& t : tensors) s += Key({t});
  return s + std::to_string(extra);
}

std::vector<torch::Tensor> PrefixTensors(const pi05::PrefixCache& p) {
  std::vector<torch::Tensor> out = {p.hidden, p.valid, p.num_valid};
  for (const auto& kv : p.kv) {
    out.push_back(kv.k);
    out.push_back(kv.v);
  }
  return out;
}

pi05::AttentionKernel Kernel(const EngineOptions& o) {
  return o.fused_attention ? pi05::AttentionKernel::kDefault : pi05::AttentionKernel::kMath;
}

}  // namespace

OptimizedEngine::OptimizedEngine(pi05::Pi05Model model, const EngineOptions& opts)
    : model_(std::move(model)), opts_(opts), device_(model_->parameters().front().device()) {
  if (opts_.cpu_threads > 0) SetCpuThreads(opts_.cpu_threads);
  text_scale_ = TextEmbedScale(*model_);
  if (opts_.cuda_graphs && device_.is_cuda()) {
    FS_CHECK(GraphStage::Supported(),
             "engine: cuda_graphs asked for, but this build has no CUDA "
             "graph support (configure with -DFORESIGHT_WITH_CUDA=ON against a CUDA libtorch)");
    FS_CHECK(opts_.static_buffers,
             "engine: cuda_graphs needs static_buffers (graphs replay "
             "fixed addresses)");
    graphs_ = true;
  } else if (opts_.cuda_graphs) {
    notes_ = "cuda_graphs has no effect on " + device_.str();
  }
  if (opts_.fused_attention && !pi05::FusedAttentionAvailable()) {
    notes_ += std::string(notes_.empty() ? "" : "; ") +
              "fused_attention has no effect (libtorch < 2 has no scaled_dot_product_attention)";
  }
}

void OptimizedEngine::Run(GraphStage& graph, const std::string& key,
                          const std::function<void()>& body) {
  if (!graphs_) {
    body();
    return;
  }
  if (graph.key() != key) graph.Capture(body, opts_.graph_warmup, key);
  graph.Replay();
}

torch::Tensor OptimizedEngine::PromptView(const torch::Tensor& t, const torch::Tensor& mask) const {
  if (opts_.static_shapes) return t;
  return t.narrow(1, 0, PromptLength(mask));
}

torch::Tensor OptimizedEngine::Vision(const pi05::PrefixInputs& in) {
  pi05::ScopedAttentionKernel kernel(Kernel(opts_));
  if (!opts_.static_buffers) return VisionTokens(*model_, in.images.to(device_));
  Stage(images_, in.images, device_);
  auto body = [this] {
    pi05::ScopedAttentionKernel k(Kernel(opts_));
    Stage(image_tokens_, VisionTokens(*model_, images_), device_);
  };
  // The first run allocates the output buffer, which the key must then name.
  if (!image_tokens_.defined()) body();
  Run(vision_graph_, Key({images_, image_tokens_}), body);
  return image_tokens_;
}

pi05::PrefixCache OptimizedEngine::Language(const pi05::PrefixInputs& in,
                                            const torch::Tensor& image_tokens) {
  pi05::ScopedAttentionKernel kernel(Kernel(opts_));
  torch::Tensor tokens = PromptView(in.tokens, in.token_mask);
  torch::Tensor token_mask = PromptView(in.token_mask, in.token_mask);
  if (!opts_.static_buffers) {
    return LanguageForward(*model_, image_tokens.to(device_), in.image_masks.to(device_),
                           tokens.to(device_), token_mask.to(device_), text_scale_);
  }
  Stage(image_tokens_, image_tokens, device_);
  Stage(image_masks_, in.image_masks, device_);
  Stage(tokens_, tokens, device_);
  Stage(token_mask_, token_mask, device_);
  auto body = [this] {
    pi05::ScopedAttentionKernel k(Kernel(opts_));
    StagePrefix(
        LanguageForward(*model_, image_tokens_, image_masks_, tokens_, token_mask_, text_scale_));
  };
  if (prefix_.kv.empty()) body();
  std::vector<torch::Tensor> touched = {image_tokens_, image_masks_, tokens_, token_mask_};
  for (const torch::Tensor& t : PrefixTensors(prefix_)) touched.push_back(t);
  Run(language_graph_, KeyOf(touched), body);
  return prefix_;
}

void OptimizedEngine::StagePrefix(const pi05::PrefixCache& prefix) {
  prefix_.kv.resize(prefix.kv.size());
  for (size_t i = 0; i < prefix.kv.size(); ++i) {
    Stage(prefix_.kv[i].k, prefix.kv[i].k, device_);
    Stage(prefix_.kv[i].v, prefix.kv[i].v, device_);
  }
  Stage(prefix_.hidden, prefix.hidden, device_);
  Stage(prefix_.valid, prefix.valid, device_);
  Stage(prefix_.num_valid, prefix.num_valid, device_);
}

torch::Tensor OptimizedEngine::Expert(const pi05::PrefixCache& prefix, const torch::Tensor& noise,
                                      int steps) {
  FS_CHECK(steps >= 1, "engine: steps must be >= 1, got ", steps);
  pi05::ScopedAttentionKernel kernel(Kernel(opts_));
  if (!opts_.static_buffers) {
    pi05::PrefixCache on_device = prefix;
    torch::Tensor x = noise.to(device_, torch::kFloat);
    if (opts_.unroll) return DenoiseUnrolled(*model_, on_device, x, steps);
    const double dt = -1.0 / steps;
    for (int i = 0; i < steps; ++i) {
      torch::Tensor t = torch::full({x.size(0)}, 1.0 + i * dt,
                                    torch::TensorOptions().dtype(torch::kDouble).device(device_));
      x = EulerStep(*model_, on_device, x, t, dt);
    }
    return x;
  }
  StagePrefix(prefix);
  Stage(noise_, noise.to(torch::kFloat), device_);
  return ExpertSteps(steps).clone();
}

torch::Tensor OptimizedEngine::ExpertSteps(int steps) {
  // Every buffer the expert reads or writes, so a new prefix shape (or buffer) re-captures.
  std::vector<torch::Tensor> touched = PrefixTensors(prefix_);
  touched.push_back(noise_);
  if (opts_.unroll) {
    auto body = [this, steps] {
      pi05::ScopedAttentionKernel k(Kernel(opts_));
      Stage(actions_, DenoiseUnrolled(*model_, prefix_, noise_, steps), device_);
    };
    if (!actions_.defined()) body();
    touched.push_back(actions_);
    Run(expert_graph_, KeyOf(touched, steps), body);
    return actions_;
  }
  // One graph per step, replayed `steps` times from a host loop; t and x are static buffers.
  const double dt = -1.0 / steps;
  Stage(x_, noise_, device_);
  if (!t_.defined() || t_.size(0) != noise_.size(0)) {
    t_ = torch::empty({noise_.size(0)},
                      torch::TensorOptions().dtype(torch::kDouble).device(device_));
  }
  auto body = [this, dt] {
    pi05::ScopedAttentionKernel k(Kernel(opts_));
    Stage(x_next_, EulerStep(*model_, prefix_, x_, t_, dt), device_);
  };
  t_.fill_(1.0);
  if (!x_next_.defined()) body();
  touched.insert(touched.end(), {x_, t_, x_next_});
  const std::string key = KeyOf(touched, steps);
  for (int i = 0; i < steps; ++i) {
    t_.fill_(1.0 + i * dt);
    Run(expert_graph_, key, body);
    x_.copy_(x_next_);
  }
  return x_;
}

}  // namespace foresight::engine
