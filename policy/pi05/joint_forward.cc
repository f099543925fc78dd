#include "policy/pi05/joint_forward.h"

#include <cmath>

#include "policy/pi05/attention.h"

namespace foresight::pi05 {
namespace {

torch::Tensor GatedAdd(const torch::Tensor& x, const torch::Tensor& y, const torch::Tensor& gate) {
  return gate.defined() ? x + gate * y : x + y;
}

}  // namespace

JointOutput JointForward(const std::vector<StreamInput>& streams, const torch::Tensor& mask,
                         const std::vector<LayerKv>* cache, bool store_kv) {
  TORCH_CHECK(!streams.empty(), "JointForward needs at least one stream");
  const GemmaConfig& ref = streams[0].model->cfg;
  const int depth = ref.depth;
  const double scale = 1.0 / std::sqrt(static_cast<double>(ref.head_dim));
  std::vector<torch::Tensor> x;
  std::vector<int64_t> lengths;
  for (const auto& s : streams) {
    TORCH_CHECK(s.model->cfg.depth == depth && s.model->cfg.head_dim == ref.head_dim,
                "streams must have equal depth and head_dim");
    x.push_back(s.x);
    lengths.push_back(s.x.size(1));
  }
  TORCH_CHECK(cache == nullptr || static_cast<int>(cache->size()) == depth,
              "cache has ", cache ? cache->size() : 0, " layers, model has ", depth);
  JointOutput out;
  for (int layer = 0; layer < depth; ++layer) {
    std::vector<torch::Tensor> qs, ks, vs, gates;
    if (cache != nullptr) {
      ks.push_back((*cache)[layer].k);
      vs.push_back((*cache)[layer].v);
    }
    for (size_t i = 0; i < streams.size(); ++i) {
      GemmaDecoderLayerImpl& l = streams[i].model->layer(layer);
      auto [h, gate] = l.input_layernorm->forward(x[i], streams[i].cond);
      auto [q, k, v] = l.self_attn->Qkv(h, streams[i].positions);
      qs.push_back(q);
      ks.push_back(k);
      vs.push_back(v);
      gates.push_back(gate);
    }
    torch::Tensor q = qs.size() == 1 ? qs[0] : torch::cat(qs, 2);
    torch::Tensor k = ks.size() == 1 ? ks[0] : torch::cat(ks, 2);
    torch::Tensor v = vs.size() == 1 ? vs[0] : torch::cat(vs, 2);
    if (store_kv) {
      const int64_t cached = cache != nullptr ? (*cache)[layer].k.size(2) : 0;
      out.kv.push_back({k.narrow(2, cached, k.size(2) - cached),
                        v.narrow(2, cached, v.size(2) - cached)});
    }
    torch::Tensor att = MergeHeads(MultiHeadAttention(q, k, v, mask, scale));
    int64_t offset = 0;
    for (size_t i = 0; i < streams.size(); ++i) {
      GemmaDecoderLayerImpl& l = streams[i].model->layer(layer);
      torch::Tensor a = att.narrow(1, offset, lengths[i]);
      offset += lengths[i];
      x[i] = GatedAdd(x[i], l.self_attn->o_proj->forward(a), gates[i]);
      auto [h, gate] = l.post_attention_layernorm->forward(x[i], streams[i].cond);
      x[i] = GatedAdd(x[i], l.mlp->forward(h), gate);
    }
  }
  for (size_t i = 0; i < streams.size(); ++i) {
    out.hidden.push_back(std::get<0>(streams[i].model->norm->forward(x[i], streams[i].cond)));
  }
  return out;
}

}  // namespace foresight::pi05
