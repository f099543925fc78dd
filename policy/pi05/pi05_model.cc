#include "policy/pi05/pi05_model.h"

#include "core/error.h"
#include "policy/pi05/attention.h"
#include "policy/pi05/init.h"

namespace foresight::pi05 {

PaliGemmaModelImpl::PaliGemmaModelImpl(const Pi05Config& cfg) {
  vision_tower = register_module("vision_tower", SiglipVisionTower(cfg.vision));
  multi_modal_projector = register_module("multi_modal_projector",
                                          MultiModalProjector(cfg.vision.width, cfg.vlm.width));
  language_model =
      register_module("language_model", GemmaModel(cfg.vlm, cfg.vocab_size, /*cond_dim=*/0));
}

PaliGemmaImpl::PaliGemmaImpl(const Pi05Config& cfg) {
  model = register_module("model", PaliGemmaModel(cfg));
}

GemmaExpertImpl::GemmaExpertImpl(const Pi05Config& cfg) {
  model = register_module("model", GemmaModel(cfg.expert, /*vocab_size=*/0, cfg.expert.width));
}

PaliGemmaWithExpertImpl::PaliGemmaWithExpertImpl(const Pi05Config& cfg) {
  paligemma = register_module("paligemma", PaliGemma(cfg));
  gemma_expert = register_module("gemma_expert", GemmaExpert(cfg));
}

Pi05ModelImpl::Pi05ModelImpl(const Pi05Config& cfg) : cfg_(cfg) {
  ValidatePi05Config(cfg, cfg.name);
  const int we = cfg.expert.width;
  paligemma_with_expert = register_module("paligemma_with_expert", PaliGemmaWithExpert(cfg));
  action_in_proj = register_module("action_in_proj", torch::nn::Linear(cfg.action_dim, we));
  action_out_proj = register_module("action_out_proj", torch::nn::Linear(we, cfg.action_dim));
  time_mlp_in = register_module("time_mlp_in", torch::nn::Linear(we, we));
  time_mlp_out = register_module("time_mlp_out", torch::nn::Linear(we, we));
  if (cfg.state_conditioning) {
    state_mlp_in = register_module("state_mlp_in", torch::nn::Linear(cfg.proprio_dim, we));
    state_mlp_out = register_module("state_mlp_out", torch::nn::Linear(we, we));
  }
  InitParameters(InitOptions{});
}

void Pi05ModelImpl::InitParameters(const InitOptions& opts) {
  InitModuleParameters(*this, opts.seed, cfg_.init_std, opts.faithful);
}

std::pair<torch::Tensor, torch::Tensor> Pi05ModelImpl::EmbedPrefix(const PrefixInputs& in) {
  const int64_t b = in.images.size(0);
  const int64_t n_cam = in.images.size(1);
  FS_CHECK(in.images.dim() == 5 && n_cam == cfg_.num_cameras &&
               in.images.size(3) == cfg_.vision.image_size_px &&
               in.images.size(4) == cfg_.vision.image_size_px,
           "EmbedPrefix: images must be [B, ", cfg_.num_cameras, ", 3, ", cfg_.vision.image_size_px,
           ", ", cfg_.vision.image_size_px, "], got ", in.images.sizes());
  FS_CHECK(in.tokens.dim() == 2 && in.tokens.size(0) == b && in.token_mask.sizes() == in.tokens.sizes(),
           "EmbedPrefix: tokens and token_mask must be [B, L] with B = ", b);
  auto& pg = *paligemma_with_expert->paligemma->model;
  torch::Tensor pixels = in.images.reshape({b * n_cam, 3, in.images.size(3), in.images.size(4)});
  torch::Tensor img = pg.multi_modal_projector->forward(pg.vision_tower->forward(pixels));
  const int64_t p = img.size(1);
  img = img.reshape({b, n_cam * p, img.size(2)});
  torch::Tensor img_valid =
      in.image_masks.to(torch::kBool).unsqueeze(-1).expand({b, n_cam, p}).reshape({b, n_cam * p});
  torch::Tensor text = pg.language_model->EmbedTokens(in.tokens);
  return {torch::cat({img.to(text.scalar_type()), text}, 1),
          torch::cat({img_valid, in.token_mask.to(torch::kBool)}, 1)};
}

PrefixCache Pi05ModelImpl::EncodePrefix(const PrefixInputs& in) {
  auto [embeds, valid] = EmbedPrefix(in);
  torch::Tensor ar = torch::zeros(valid.sizes(), valid.options().dtype(torch::kLong));
  torch::Tensor mask = MakeAttnMask(valid, ar);
  StreamInput s{&vlm(), embeds, PositionsFromValid(valid), torch::Tensor()};
  JointOutput out = JointForward({s}, mask, nullptr, /*store_kv=*/true);
  return PrefixCache{std::move(out.kv), out.hidden[0], valid, valid.to(torch::kLong).sum(1)};
}

torch::Tensor Pi05ModelImpl::Condition(const torch::Tensor& t, const torch::Tensor& state) {
  const auto dtype = time_mlp_in->weight.scalar_type();
  torch::Tensor emb = TimeEmbedding(t, cfg_.expert.width, cfg_.time_min_period,
                                    cfg_.time_max_period, dtype);
  torch::Tensor c = torch::silu(time_mlp_out->forward(torch::silu(time_mlp_in->forward(emb))));
  if (cfg_.state_conditioning) {
    FS_CHECK(state.defined(), "this model is state-conditioned (VLASH): a state input is required");
    FS_CHECK(state.dim() == 2 && state.size(1) == cfg_.proprio_dim, "state must be [B, ",
             cfg_.proprio_dim, "], got ", state.sizes());
    c = c + state_mlp_out->forward(torch::silu(state_mlp_in->forward(state.to(dtype))));
  } else {
    FS_CHECK(!state.defined(), "this model has no state conditioning; state input given");
  }
  return c;
}

Pi05ModelImpl::Suffix Pi05ModelImpl::EmbedSuffix(const torch::Tensor& x_t, const torch::Tensor& t,
                                                 const SuffixConditioning& cond, bool joint) {
  FS_CHECK(x_t.dim() == 3 && x_t.size(1) == cfg_.chunk_len && x_t.size(2) == cfg_.action_dim,
           "x_t must be [B, ", cfg_.chunk_len, ", ", cfg_.action_dim, "], got ", x_t.sizes());
  const int64_t b = x_t.size(0);
  Suffix s;
  torch::Tensor act = action_in_proj->forward(x_t.to(action_in_proj->weight.scalar_type()));
  const auto long_opts = torch::TensorOptions().dtype(torch::kLong).device(x_t.device());
  torch::Tensor act_ar = torch::zeros({b, cfg_.chunk_len}, long_opts);
  act_ar.select(1, 0).fill_(1);
  if (cond.future.defined()) {
    FS_CHECK(cond.future.dim() == 3 && cond.future.size(0) == b &&
                 cond.future.size(2) == cfg_.expert.width,
             "future tokens must be [B, F, ", cfg_.expert.width, "], got ", cond.future.sizes());
    s.num_future = cond.future.size(1);
    torch::Tensor fut_ar = torch::zeros({b, s.num_future}, long_opts);
    // kConsistent: the future tokens open their own block, so the prefix never sees them.
    // kJetsonPi: they share the prefix block; only a joint forward lets the prefix see them.
    if (cfg_.future_mask == FutureMaskMode::kConsistent || !joint) fut_ar.select(1, 0).fill_(1);
    s.embeds = torch::cat({cond.future.to(act.scalar_type()), act}, 1);
    s.ar = torch::cat({fut_ar, act_ar}, 1);
  } else {
    s.embeds = act;
    s.ar = act_ar;
  }
  s.cond = Condition(t, cond.state);
  return s;
}

torch::Tensor Pi05ModelImpl::ActionsFromHidden(const torch::Tensor& suffix_hidden) {
  torch::Tensor h = suffix_hidden.narrow(1, suffix_hidden.size(1) - cfg_.chunk_len, cfg_.chunk_len);
  const auto& w = action_out_proj->weight;
  if (w.scalar_type() == torch::kDouble) return action_out_proj->forward(h);
  // openpi projects actions out in fp32 even when the model runs in bf16.
  return torch::nn::functional::linear(h.to(torch::kFloat), w.to(torch::kFloat),
                                       action_out_proj->bias.to(torch::kFloat));
}

torch::Tensor Pi05ModelImpl::Velocity(const PrefixCache& prefix, const torch::Tensor& x_t,
                                      const torch::Tensor& t, const SuffixConditioning& cond) {
  Suffix s = EmbedSuffix(x_t, t, cond, /*joint=*/false);
  const int64_t b = x_t.size(0), ts = s.embeds.size(1), tp = prefix.valid.size(1);
  // Suffix rows of the joint mask: every valid prefix key (cum 0 <= any suffix cum), then the
  // suffix block structure (the prefix adds 0 to the cumulative flags).
  torch::Tensor suffix_valid = torch::ones({b, ts}, prefix.valid.options().dtype(torch::kBool));
  torch::Tensor mask = torch::cat({prefix.valid.unsqueeze(1).expand({b, ts, tp}),
                                   MakeAttnMask(suffix_valid, s.ar)},
                                  2);
  torch::Tensor pos = prefix.num_valid.unsqueeze(1) + PositionsFromValid(suffix_valid);
  StreamInput stream{&expert(), s.embeds, pos, s.cond};
  JointOutput out = JointForward({stream}, mask, &prefix.kv, /*store_kv=*/false);
  return ActionsFromHidden(out.hidden[0]);
}

torch::Tensor Pi05ModelImpl::JointVelocity(const PrefixInputs& in, const torch::Tensor& x_t,
                                           const torch::Tensor& t,
                                           const SuffixConditioning& cond) {
  auto [prefix_embeds, prefix_valid] = EmbedPrefix(in);
  Suffix s = EmbedSuffix(x_t, t, cond, /*joint=*/true);
  const int64_t b = x_t.size(0), ts = s.embeds.size(1), tp = prefix_valid.size(1);
  const auto dev = prefix_valid.device();
  torch::Tensor valid = torch::cat(
      {prefix_valid, torch::ones({b, ts}, torch::TensorOptions().dtype(torch::kBool).device(dev))},
      1);
  torch::Tensor ar = torch::cat(
      {torch::zeros({b, tp}, torch::TensorOptions().dtype(torch::kLong).device(dev)), s.ar}, 1);
  torch::Tensor mask = MakeAttnMask(valid, ar);
  torch::Tensor pos = PositionsFromValid(valid);
  StreamInput ps{&vlm(), prefix_embeds, pos.narrow(1, 0, tp), torch::Tensor()};
  StreamInput ss{&expert(), s.embeds.to(prefix_embeds.scalar_type()), pos.narrow(1, tp, ts), s.cond};
  JointOutput out = JointForward({ps, ss}, mask, nullptr, /*store_kv=*/false);
  return ActionsFromHidden(out.hidden[1]);
}

torch::Tensor Pi05ModelImpl::SampleActions(const PrefixCache& prefix, const torch::Tensor& noise,
                                           int steps, const SuffixConditioning& cond,
                                           const RtcGuidance* guidance) {
  const int64_t b = noise.size(0);
  const PrefixCache* use = &prefix;
  PrefixCache copy;
  if (guidance != nullptr && !prefix.kv.empty() && prefix.kv[0].k.is_inference()) {
    // Tensors made under InferenceMode cannot be saved for backward; the VJP needs normal ones.
    copy = prefix;
    for (auto& kv : copy.kv) {
      kv.k = kv.k.clone();
      kv.v = kv.v.clone();
    }
    copy.valid = prefix.valid.clone();
    copy.num_valid = prefix.num_valid.clone();
    use = &copy;
  }
  VelocityFn fn = [&](const torch::Tensor& x, double t) {
    return Velocity(*use, x,
                    torch::full({b}, t, torch::TensorOptions().dtype(torch::kDouble).device(x.device())),
                    cond);
  };
  return EulerSample(fn, noise, steps, guidance);
}

namespace {

torch::Tensor MaskedFlowLoss(const torch::Tensor& v, const torch::Tensor& target,
                             const torch::Tensor& step_mask) {
  torch::Tensor per_step = (v - target.to(v.scalar_type())).pow(2).mean(-1);  // [B, H]
  if (!step_mask.defined()) return per_step.mean();
  torch::Tensor m = step_mask.to(per_step.scalar_type());
  return (per_step * m).sum() / m.sum().clamp_min(1.0);
}

}  // namespace

torch::Tensor Pi05ModelImpl::FlowMatchingLoss(const PrefixInputs& in, const torch::Tensor& actions,
                                              const torch::Tensor& noise, const torch::Tensor& t,
                                              const SuffixConditioning& cond,
                                              const torch::Tensor& step_mask) {
  torch::Tensor tt = t.to(actions.scalar_type()).view({-1, 1, 1});
  torch::Tensor x_t = tt * noise + (1.0 - tt) * actions;
  return MaskedFlowLoss(JointVelocity(in, x_t, t, cond), noise - actions, step_mask);
}

torch::Tensor Pi05ModelImpl::FlowMatchingLoss(const PrefixCache& prefix,
                                              const torch::Tensor& actions,
                                              const torch::Tensor& noise, const torch::Tensor& t,
                                              const SuffixConditioning& cond,
                                              const torch::Tensor& step_mask) {
  FS_CHECK(cfg_.future_mask == FutureMaskMode::kConsistent || !cond.future.defined(),
           "a cached prefix needs future_mask: consistent (jetson_pi lets the prefix attend to "
           "the future tokens)");
  torch::Tensor tt = t.to(actions.scalar_type()).view({-1, 1, 1});
  torch::Tensor x_t = tt * noise + (1.0 - tt) * actions;
  return MaskedFlowLoss(Velocity(prefix, x_t, t, cond), noise - actions, step_mask);
}

}  // namespace foresight::pi05
