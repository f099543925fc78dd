#include "policy/pi05/param_count.h"

namespace foresight::pi05 {
namespace {

using i64 = std::int64_t;

i64 Linear(i64 in, i64 out, bool bias = true) { return in * out + (bias ? out : 0); }

i64 GemmaLayers(const GemmaConfig& g, i64 cond_dim) {
  const i64 w = g.width, hd = g.head_dim;
  const i64 attn = Linear(w, g.num_heads * hd, false) + 2 * Linear(w, g.num_kv_heads * hd, false) +
                   Linear(g.num_heads * hd, w, false);
  const i64 mlp = 3 * w * g.mlp_dim;
  const i64 norm = cond_dim > 0 ? Linear(cond_dim, 3 * w) : w;
  return g.depth * (attn + mlp + 2 * norm) + norm;  // + final norm
}

i64 PreLnBlock(i64 w, i64 ffn) { return 4 * w + 4 * Linear(w, w) + Linear(w, ffn) + Linear(ffn, w); }

}  // namespace

std::int64_t CountCorrectionParameters(const CorrectionConfig& c, int vlm_dim, int token_dim,
                                       int action_dim, int proprio_dim) {
  const i64 d = token_dim, f = static_cast<i64>(c.ffn_multiplier) * token_dim;
  const i64 reducer = c.num_tokens * d + Linear(vlm_dim, d) + 4 * Linear(d, d) + 2 * d +
                      Linear(d, f) + Linear(f, d);
  const i64 e = c.action_embed_dim;
  const i64 action = Linear(action_dim, e) + 2 * e + PreLnBlock(e, c.ffn_multiplier * e) +
                     Linear(2 * e, c.action_encoder_out_dim);
  const i64 proprio = Linear(proprio_dim, c.proprio_embed_dim) +
                      Linear(c.proprio_embed_dim, c.proprio_embed_dim);
  const i64 time = Linear(3 + c.time_fourier_dim, c.time_embed_dim) +
                   Linear(c.time_embed_dim, c.time_embed_dim);
  const i64 g = c.action_encoder_out_dim + c.proprio_embed_dim + c.time_embed_dim;
  const i64 head = Linear(g, d) + Linear(g, 2 * d) + 2 * PreLnBlock(d, f) + 2 * Linear(d, d);
  return reducer + action + proprio + time + head;
}

ParameterCounts CountParameters(const Pi05Config& cfg) {
  ParameterCounts p;
  const SiglipConfig& v = cfg.vision;
  const i64 vw = v.width;
  p.vision = Linear(3 * v.patch_size_px * v.patch_size_px, vw) + i64{v.num_patches()} * vw +
             v.depth * (PreLnBlock(vw, v.mlp_dim)) + 2 * vw;
  p.projector = Linear(vw, cfg.vlm.width);
  p.vlm_embedding = i64{cfg.vocab_size} * cfg.vlm.width;
  p.vlm = p.vlm_embedding + GemmaLayers(cfg.vlm, 0);
  p.expert = GemmaLayers(cfg.expert, cfg.expert.width);
  const i64 we = cfg.expert.width;
  p.projections = Linear(cfg.action_dim, we) + Linear(we, cfg.action_dim) + 2 * Linear(we, we);
  if (cfg.state_conditioning) p.projections += Linear(cfg.proprio_dim, we) + Linear(we, we);
  if (cfg.correction.enabled) {
    p.correction = CountCorrectionParameters(cfg.correction, cfg.vlm.width, cfg.expert.width,
                                             cfg.action_dim, cfg.proprio_dim);
  }
  return p;
}

}  // namespace foresight::pi05
