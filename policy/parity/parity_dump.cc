#include "policy/parity/parity_dump.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "policy/pi05/attention.h"
#include "policy/pi05/joint_forward.h"
#include "policy/pi05/pi05_model.h"

namespace foresight::parity {

void WriteSafetensors(const std::string& path, const std::map<std::string, torch::Tensor>& tensors,
                      const std::map<std::string, std::string>& metadata) {
  nlohmann::ordered_json header;
  header["__metadata__"] = metadata;
  std::vector<torch::Tensor> data;
  std::uint64_t offset = 0;
  for (const auto& [name, t0] : tensors) {
    torch::Tensor t = t0.detach().cpu().contiguous();
    std::string dtype;
    switch (t.scalar_type()) {
      case torch::kFloat: dtype = "F32"; break;
      case torch::kDouble: dtype = "F64"; break;
      case torch::kLong: dtype = "I64"; break;
      default: throw Error(StrCat("WriteSafetensors: unsupported dtype for '", name, "'"));
    }
    const std::uint64_t bytes = t.numel() * t.element_size();
    header[name] = {{"dtype", dtype}, {"shape", t.sizes().vec()}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
    data.push_back(t);
  }
  std::string h = header.dump();
  while (h.size() % 8 != 0) h.push_back(' ');
  if (auto parent = std::filesystem::path(path).parent_path(); !parent.empty()) {
    std::filesystem::create_directories(parent);
  }
  std::ofstream out(path, std::ios::binary);
  FS_CHECK(out.good(), path, ": cannot open for writing");
  const std::uint64_t n = h.size();
  unsigned char len[8];
  for (int i = 0; i < 8; ++i) len[i] = static_cast<unsigned char>((n >> (8 * i)) & 0xff);
  out.write(reinterpret_cast<const char*>(len), 8);
  out.write(h.data(), static_cast<std::streamsize>(h.size()));
  for (const auto& t : data) {
    out.write(static_cast<const char*>(t.data_ptr()), static_cast<std::streamsize>(t.numel() * t.element_size()));
  }
  FS_CHECK(out.good(), path, ": write failed");
}

void DumpParity(const pi05::Pi05Config& cfg, std::uint64_t seed, const std::string& path) {
  using namespace pi05;
  torch::NoGradGuard no_grad;
  Pi05Model m(cfg);
  m->InitParameters({seed, /*faithful=*/false});  // non-trivial norm weights too
  m->eval();
  auto& pg = *m->paligemma_with_expert->paligemma->model;
  std::map<std::string, torch::Tensor> out;
  for (const auto& p : pg.vision_tower->named_parameters()) out["vision_tower." + p.key()] = p.value();
  for (const auto& p : pg.language_model->named_parameters()) out["language_model." + p.key()] = p.value();

  torch::manual_seed(seed);
  const int s = cfg.vision.image_size_px;
  torch::Tensor pixels = torch::rand({2, 3, s, s}) * 2 - 1;
  out["input.pixels"] = pixels;
  out["output.vision"] = pg.vision_tower->forward(pixels);

  const int t = cfg.max_token_len;
  torch::Tensor ids = torch::randint(0, cfg.vocab_size, {1, t}, torch::kLong);
  out["input.ids"] = ids;
  torch::Tensor valid = torch::ones({1, t}, torch::kBool);
  torch::Tensor causal = MakeAttnMask(valid, torch::ones({1, t}, torch::kLong));
  StreamInput stream{&m->vlm(), m->vlm().EmbedTokens(ids), PositionsFromValid(valid), torch::Tensor()};
  out["output.gemma"] = JointForward({stream}, causal, nullptr, false).hidden[0];

  nlohmann::json c = {
      {"vision", {{"image_size", s}, {"patch_size", cfg.vision.patch_size_px},
                  {"hidden_size", cfg.vision.width}, {"intermediate_size", cfg.vision.mlp_dim},
                  {"num_hidden_layers", cfg.vision.depth}, {"num_attention_heads", cfg.vision.num_heads},
                  {"layer_norm_eps", cfg.vision.layer_norm_eps}}},
      {"gemma", {{"vocab_size", cfg.vocab_size}, {"hidden_size", cfg.vlm.width},
                 {"intermediate_size", cfg.vlm.mlp_dim}, {"num_hidden_layers", cfg.vlm.depth},
                 {"num_attention_heads", cfg.vlm.num_heads},
                 {"num_key_value_heads", cfg.vlm.num_kv_heads}, {"head_dim", cfg.vlm.head_dim},
                 {"rms_norm_eps", cfg.vlm.rms_norm_eps}, {"rope_theta", cfg.vlm.rope_base}}}};
  WriteSafetensors(path, out, {{"config", c.dump()}, {"producer", "foresight model dump-parity"},
                               {"torch_version", TORCH_VERSION}});
}

}  // namespace foresight::parity
