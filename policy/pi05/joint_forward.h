// One forward pass of several Gemma streams over one concatenated sequence (pi0.5's "mixture of
// experts over one sequence", reference section 3.4): per layer every stream computes q/k/v with
// its own weights, all queries attend jointly over all keys (optionally after cached prefix
// keys), and each stream applies its own output projection, norms and MLP.
#ifndef FORESIGHT_POLICY_PI05_JOINT_FORWARD_H_
#define FORESIGHT_POLICY_PI05_JOINT_FORWARD_H_

#include <torch/torch.h>

#include <vector>

#include "policy/pi05/gemma.h"

namespace foresight::pi05 {

// Keys and values of one layer after RoPE: [B, Hkv, T, D] each.
struct LayerKv {
  torch::Tensor k;
  torch::Tensor v;
};

struct StreamInput {
  GemmaModelImpl* model = nullptr;
  torch::Tensor x;          // [B, T, W] input embeddings
  torch::Tensor positions;  // [B, T] int64 RoPE positions
  torch::Tensor cond;       // [B, C] adaRMS condition (expert stream) or undefined
};

struct JointOutput {
  std::vector<torch::Tensor> hidden;  // per stream, after the stream's final norm
  std::vector<LayerKv> kv;            // per layer, keys/values of all streams (if requested)
};

// mask: [B, Tq, Tk] bool where Tq = sum of stream lengths and Tk = cached length + Tq; query and
// key order is stream order, with cached keys first. cache: per-layer keys/values prepended to
// every layer's keys (nullptr for none). store_kv: return this pass's per-layer keys/values.
JointOutput JointForward(const std::vector<StreamInput>& streams, const torch::Tensor& mask,
                         const std::vector<LayerKv>* cache, bool store_kv);

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_JOINT_FORWARD_H_
