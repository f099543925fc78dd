#include "policy/train/checkpoint.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/fnv.h"
#include "core/paths.h"
#include "policy/train/model_config_yaml.h"
#include "policy/train/trained_processing.h"
#include "policy/weights/module_loader.h"
#include "policy/weights/tensor_map.h"
#include "policy/weights/torch_tensor.h"

namespace foresight::train {

namespace fs = std::filesystem;

namespace {

void WriteText(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    FS_CHECK(out.good(), "cannot write ", tmp);
    out << text;
    FS_CHECK(out.good(), "error writing ", tmp);
  }
  fs::rename(tmp, path);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  FS_CHECK(in.good(), "cannot read ", path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Parses a model config YAML string with the loader of configs/model/*.yaml, so the
// checkpoint's config gets exactly the same validation.
pi05::Pi05Config ParseModelYaml(const std::string& yaml, const std::string& where) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw Error(StrCat(where, ": bad foresight.model_config: cannot read YAML: ", e.what()));
  }
  try {
    return pi05::ParsePi05Config(node, "foresight.model_config");
  } catch (const std::exception& e) {
    throw Error(StrCat(where, ": bad foresight.model_config: ", e.what()));
  }
}

std::string Trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

constexpr char kBaseFnvKey[] = "foresight.base_model_fnv";
constexpr int kMaxBaseDepth = 4;

// Writes the module's tensors except those equal (after `cast`) to the base's.
void SaveDeltaModule(const torch::nn::Module& module, const std::string& path,
                     const std::string& base_model, std::map<std::string, std::string> meta,
                     std::optional<weights::DType> cast) {
  const weights::TensorMap base = weights::TensorMap::Open(base_model);
  auto differs = [&](const std::string& name, const at::Tensor& t) {
    if (base.Contains(name)) {
      const at::Tensor b = weights::ReadTensor(base.Find(name));
      if (b.scalar_type() == t.scalar_type() && b.sizes() == t.sizes() && torch::equal(b, t)) {
        return false;
      }
    }
    return true;
  };
  meta[kBaseFnvKey] = FileFnv64(base_model);
  weights::SaveModule(module, path, meta, cast, differs);
}

// Loads the model weights of `info`, first those of its base chain when it is a delta.
void LoadModelWeights(const CheckpointInfo& info, const pi05::Pi05Config& expected,
                      pi05::Pi05ModelImpl& model, int depth, bool new_state_mlp) {
  const std::string path = info.dir + "/model.safetensors";
  auto it = info.metadata.find(kBaseFnvKey);
  if (it == info.metadata.end()) {
    weights::LoadOptions o;
    if (new_state_mlp) o.allow_missing = {"state_mlp_in.*", "state_mlp_out.*"};
    weights::LoadCheckpoint(model, path, weights::Layout::kForesight, o);
    return;
  }
  FS_CHECK(depth < kMaxBaseDepth, path, ": base checkpoints nested deeper than ", kMaxBaseDepth);
  const std::string txt = info.dir + "/base.txt";
  FS_CHECK(fs::exists(txt), path,
           " holds only the tensors that differ from a base checkpoint, but ", txt,
           " (which names the base directory) is missing");
  const std::string rel = Trim(ReadText(txt));
  FS_CHECK(!rel.empty(), txt, ": empty (expected the base checkpoint directory)");
  const std::string base_dir = (fs::path(info.dir) / rel).lexically_normal().string();
  const std::string base_model = base_dir + "/model.safetensors";
  FS_CHECK(fs::exists(base_model), txt, ": base '", rel, "' -> ", base_model, " does not exist");
  const std::string fnv = FileFnv64(base_model);
  FS_CHECK(fnv == it->second, path, ": was exported against a base whose model.safetensors has ",
           kBaseFnvKey, " ", it->second, ", but ", base_model, " has ", fnv,
           " (the base was retrained or replaced)");
  CheckpointInfo base = ReadCheckpointInfo(base_dir);
  const bool adds_state = expected.state_conditioning && !base.model_config.state_conditioning;
  pi05::Pi05Config base_expected = expected;
  if (adds_state) base_expected.state_conditioning = false;
  CheckSameConfig(base, base_expected, /*model_weights_only=*/true);
  LoadModelWeights(base, base_expected, model, depth + 1, new_state_mlp || adds_state);
  if (adds_state) {
    const weights::TensorMap delta = weights::TensorMap::Open(path);
    for (const char* name : {"state_mlp_in.weight", "state_mlp_out.weight"}) {
      FS_CHECK(delta.Contains(name), path,
               ": the model is state-conditioned but neither this delta nor its base ", base_dir,
               " holds ", name);
    }
  }
  weights::LoadOptions o;
  o.allow_missing = {"*"};
  weights::LoadCheckpoint(model, path, weights::Layout::kForesight, o);
}

}  // namespace

std::string FileFnv64(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  FS_CHECK(in.good(), "cannot read ", path);
  Fnv1a64 f(kFnvTruncatedBasis);
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    f.Bytes(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(f.h));
  return hex;
}

void ExportCheckpoint(const std::string& dir, pi05::Pi05ModelImpl& model,
                      correction::FutureCorrectionImpl* correction, const pi05::Pi05Config& cfg,
                      const preprocess::NormStatsSet& stats,
                      std::map<std::string, std::string> metadata, weights::DType dtype,
                      const std::string& base_dir) {
  fs::create_directories(dir);
  const std::string cfg_yaml = ModelConfigToYaml(cfg);
  WriteText(dir + "/model_config.yaml", cfg_yaml);
  if (metadata.count("foresight.train_config"))
    WriteText(dir + "/train_config.yaml", metadata["foresight.train_config"]);
  preprocess::WriteNormStats(dir + "/norm_stats.json", stats);
  metadata["foresight.model_config"] = cfg_yaml;
  metadata["foresight.norm_stats"] = ReadText(dir + "/norm_stats.json");
  std::optional<weights::DType> cast;
  if (dtype != weights::DType::kF32) cast = dtype;
  const std::string base_txt = dir + "/base.txt";
  if (base_dir.empty()) {
    weights::SaveModule(model, dir + "/model.safetensors", metadata, cast);
    if (fs::exists(base_txt)) fs::remove(base_txt);
  } else {
    SaveDeltaModule(model, dir + "/model.safetensors", base_dir + "/model.safetensors", metadata,
                    cast);
    WriteText(base_txt, fs::relative(fs::absolute(base_dir), fs::absolute(dir)).string() + "\n");
  }
  const std::string corr_path = dir + "/correction.safetensors";
  if (correction != nullptr) {
    weights::SaveModule(*correction, corr_path,
                        {{"foresight.model_config", cfg_yaml}, {"foresight.part", "correction"}},
                        cast);
  } else if (fs::exists(corr_path)) {
    fs::remove(corr_path);
  }
}

CheckpointInfo ReadCheckpointInfo(const std::string& dir_in) {
  CheckpointInfo info;
  info.dir = RepoPath(dir_in);
  const std::string model_path = info.dir + "/model.safetensors";
  FS_CHECK(fs::exists(model_path), "checkpoint '", info.dir, "': no model.safetensors");
  weights::TensorMap map = weights::TensorMap::Open(model_path);
  info.metadata = map.metadata();
  auto it = info.metadata.find("foresight.model_config");
  FS_CHECK(it != info.metadata.end(), model_path,
           ": no foresight.model_config in __metadata__ (not a foresight training checkpoint)");
  info.model_config = ParseModelYaml(it->second, model_path);
  info.norm_stats = preprocess::LoadNormStats(info.dir + "/norm_stats.json");
  auto tk = info.metadata.find("foresight.tokenizer_config");
  info.tokenizer_config = tk != info.metadata.end() ? tk->second : "configs/tokenizer/small.yaml";
  info.has_correction = fs::exists(info.dir + "/correction.safetensors");
  return info;
}

void CheckSameConfig(const CheckpointInfo& info, const pi05::Pi05Config& expected_in,
                     bool model_weights_only) {
  pi05::Pi05Config expected = expected_in;
  if (model_weights_only) {  // these two live in correction.safetensors
    expected.correction.residual_mean = info.model_config.correction.residual_mean;
    expected.correction.delta_tokens = info.model_config.correction.delta_tokens;
  }
  // Both sides re-emitted from parsed configs, so a field added after a checkpoint was written
  // compares as its default.
  const auto diff =
      DiffConfigYaml(ModelConfigToYaml(info.model_config), ModelConfigToYaml(expected));
  if (diff.empty()) return;
  std::string list;
  for (size_t i = 0; i < diff.size() && i < 12; ++i) list += "\n  " + diff[i];
  if (diff.size() > 12) list += StrCat("\n  ... and ", diff.size() - 12, " more");
  throw Error(StrCat("checkpoint '", info.dir, "' was trained with model config '",
                     info.model_config.name, "', which differs from the requested config '",
                     expected.name, "' in ", diff.size(),
                     " field(s) (checkpoint != requested):", list));
}

void LoadCheckpointWeights(const CheckpointInfo& info, const pi05::Pi05Config& expected,
                           pi05::Pi05ModelImpl& model, correction::FutureCorrectionImpl* correction,
                           bool new_state_mlp) {
  CheckSameConfig(info, expected);
  FS_CHECK(!new_state_mlp || !expected.state_conditioning, info.dir,
           ": new_state_mlp, but the checkpoint already has a state MLP");
  LoadModelWeights(info, expected, model, 0, new_state_mlp);
  if (correction != nullptr && info.has_correction) {
    weights::LoadOptions o;
    // A delta table the checkpoint does not have keeps its zero init (correction.delta_tokens).
    if (correction->cfg.delta_tokens && !info.model_config.correction.delta_tokens)
      o.allow_missing = {"delta_embed.*"};
    weights::LoadCheckpoint(*correction, info.dir + "/correction.safetensors",
                            weights::Layout::kForesight, o);
  }
}

std::unique_ptr<pi05::Pi05Policy> LoadTrainedPolicy(const std::string& dir,
                                                    const pi05::DeviceOptions& dev) {
  CheckpointInfo info = ReadCheckpointInfo(dir);
  const pi05::Pi05Config& cfg = info.model_config;
  pi05::Pi05Model model(cfg);
  correction::FutureCorrection corr{nullptr};
  if (info.has_correction) {
    corr = correction::FutureCorrection(cfg.correction, cfg.vlm.width, cfg.expert.width,
                                        cfg.action_dim, cfg.proprio_dim);
  }
  LoadCheckpointWeights(info, cfg, *model, info.has_correction ? corr.get() : nullptr);
  auto tok = text::LoadTokenizerConfig(RepoPath(info.tokenizer_config));
  return std::make_unique<pi05::Pi05Policy>(model, corr,
                                            MakeTrainedInputProcessing(info.norm_stats, tok), dev);
}

}  // namespace foresight::train
