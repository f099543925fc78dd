// A small torch::nn::Module tree that reproduces openpi's PyTorch π0.5 parameter names (nested
// modules, ModuleLists, a buffer) at toy sizes, for checkpoint-loading tests.
#ifndef FORESIGHT_TESTS_POLICY_IO_TINY_PI_MODULE_H_
#define FORESIGHT_TESTS_POLICY_IO_TINY_PI_MODULE_H_

#include <torch/torch.h>

namespace foresight::testing_util {

// A plain container node: children are added by name.
struct Node : torch::nn::Module {
  template <typename M>
  std::shared_ptr<M> Add(const std::string& name, std::shared_ptr<M> m) {
    return register_module(name, std::move(m));
  }
  template <typename Holder>
  Holder Add(const std::string& name, Holder h) {
    register_module(name, h.ptr());
    return h;
  }
};

inline std::shared_ptr<Node> GemmaLayer(int d, bool ada) {
  auto layer = std::make_shared<Node>();
  auto attn = layer->Add("self_attn", std::make_shared<Node>());
  attn->Add("q_proj", torch::nn::Linear(torch::nn::LinearOptions(d, d).bias(false)));
  attn->Add("k_proj", torch::nn::Linear(torch::nn::LinearOptions(d, 2).bias(false)));
  auto mlp = layer->Add("mlp", std::make_shared<Node>());
  mlp->Add("gate_proj", torch::nn::Linear(torch::nn::LinearOptions(d, 2 * d).bias(false)));
  mlp->Add("down_proj", torch::nn::Linear(torch::nn::LinearOptions(2 * d, d).bias(false)));
  auto norm = layer->Add("input_layernorm", std::make_shared<Node>());
  if (ada) {
    norm->Add("dense", torch::nn::Linear(d, 3 * d));
  } else {
    norm->register_parameter("weight", torch::zeros({d}));
  }
  return layer;
}

// paligemma_with_expert.{paligemma.model.{vision_tower,multi_modal_projector,language_model},
// gemma_expert.model} + action_in_proj, time_mlp_in; vocab 11, widths 6 (VLM) / 4 (expert).
inline std::shared_ptr<Node> MakeTinyPi(int layers = 2) {
  auto root = std::make_shared<Node>();
  auto pwe = root->Add("paligemma_with_expert", std::make_shared<Node>());
  auto pg_model =
      pwe->Add("paligemma", std::make_shared<Node>())->Add("model", std::make_shared<Node>());
  auto vision = pg_model->Add("vision_tower", std::make_shared<Node>())
                    ->Add("vision_model", std::make_shared<Node>());
  vision->Add("embeddings", std::make_shared<Node>())
      ->Add("patch_embedding", torch::nn::Conv2d(torch::nn::Conv2dOptions(3, 6, 2).stride(2)));
  auto vis_layers =
      vision->Add("encoder", std::make_shared<Node>())->Add("layers", torch::nn::ModuleList());
  for (int i = 0; i < layers; ++i) {
    auto l = std::make_shared<Node>();
    l->Add("self_attn", std::make_shared<Node>())->Add("q_proj", torch::nn::Linear(6, 6));
    l->Add("layer_norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({6})));
    vis_layers->push_back(l);
  }
  pg_model->Add("multi_modal_projector", std::make_shared<Node>())
      ->Add("linear", torch::nn::Linear(6, 6));
  auto lm = pg_model->Add("language_model", std::make_shared<Node>());
  lm->Add("embed_tokens", torch::nn::Embedding(11, 6));
  auto lm_layers = lm->Add("layers", torch::nn::ModuleList());
  for (int i = 0; i < layers; ++i) lm_layers->push_back(GemmaLayer(6, false));
  lm->Add("norm", std::make_shared<Node>())->register_parameter("weight", torch::zeros({6}));
  auto expert =
      pwe->Add("gemma_expert", std::make_shared<Node>())->Add("model", std::make_shared<Node>());
  auto ex_layers = expert->Add("layers", torch::nn::ModuleList());
  for (int i = 0; i < layers; ++i) ex_layers->push_back(GemmaLayer(4, true));
  expert->Add("rotary_emb", std::make_shared<Node>())
      ->register_buffer("inv_freq", torch::rand({2}));
  root->Add("action_in_proj", torch::nn::Linear(5, 4));
  root->Add("time_mlp_in", torch::nn::Linear(4, 4));
  return root;
}

// name -> tensor of the module's parameters and buffers (shared storage).
inline std::vector<std::pair<std::string, torch::Tensor>> StateOf(const torch::nn::Module& m) {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  for (const auto& p : m.named_parameters(true)) out.emplace_back(p.key(), p.value());
  for (const auto& b : m.named_buffers(true)) out.emplace_back(b.key(), b.value());
  return out;
}

}  // namespace foresight::testing_util

#endif  // FORESIGHT_TESTS_POLICY_IO_TINY_PI_MODULE_H_
