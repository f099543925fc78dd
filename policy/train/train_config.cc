#include "policy/train/train_config.h"

#include <yaml-cpp/yaml.h>

#include <sstream>

#include "core/error.h"
#include "core/yaml_fields.h"

namespace foresight::train {

TrainMode ParseTrainMode(const std::string& name) {
  if (name == "bc") return TrainMode::kBc;
  if (name == "vlash") return TrainMode::kVlash;
  if (name == "correction1") return TrainMode::kCorrectionStage1;
  if (name == "correction2") return TrainMode::kCorrectionStage2;
  throw Error(StrCat("unknown train mode '", name, "' (bc, vlash, correction1, correction2)"));
}

const char* TrainModeName(TrainMode mode) {
  switch (mode) {
    case TrainMode::kBc:
      return "bc";
    case TrainMode::kVlash:
      return "vlash";
    case TrainMode::kCorrectionStage1:
      return "correction1";
    case TrainMode::kCorrectionStage2:
      return "correction2";
  }
  return "?";
}

namespace {

// Sets root[a][b]... = YAML::Load(value) for "a.b...=value".
void ApplyOverride(YAML::Node root, const std::string& text, const std::string& source) {
  const auto eq = text.find('=');
  FS_CHECK(eq != std::string::npos && eq > 0, source, ": override '", text,
           "' is not of the form key=value");
  const std::string key = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (!next.IsDefined() || next.IsNull()) next = YAML::Node(YAML::NodeType::Map);
    chain.back()[parts[i]] = next;
    chain.push_back(chain.back()[parts[i]]);
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw Error(StrCat(source, ": override '", text, "': bad value: ", e.what()));
  }
  chain.back()[parts.back()] = parsed;
}

}  // namespace

TrainConfig LoadTrainConfig(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root = LoadYamlFile(path);
  FS_CHECK(root.IsMap(), path, ": a training config must be a mapping");
  for (const auto& o : overrides) ApplyOverride(root, o, path + " (--set)");
  YamlFields f(root, path);
  f.RejectUnknown({"run",
                   "mode",
                   "model_config",
                   "tokenizer_config",
                   "init_from",
                   "export_base",
                   "steps",
                   "batch_size",
                   "seed",
                   "workers",
                   "prefetch_batches",
                   "torch_threads",
                   "device",
                   "bf16_autocast",
                   "log_every",
                   "checkpoint_every",
                   "export_dtype",
                   "expert_only",
                   "cache_prefix",
                   "data",
                   "augment",
                   "optim",
                   "vlash",
                   "correction"});
  TrainConfig c;
  c.source = path;
  c.run = f.Get<std::string>("run", c.run);
  c.mode = ParseTrainMode(f.Get<std::string>("mode", "bc"));
  c.model_config = f.Get<std::string>("model_config", c.model_config);
  c.tokenizer_config = f.Get<std::string>("tokenizer_config", c.tokenizer_config);
  c.init_from = f.Get<std::string>("init_from", c.init_from);
  c.export_base = f.Get<std::string>("export_base", c.export_base);
  c.steps = f.Get<std::int64_t>("steps", c.steps);
  c.batch_size = f.Get<int>("batch_size", c.batch_size);
  c.seed = f.Get<std::uint64_t>("seed", c.seed);
  c.workers = f.Get<int>("workers", c.workers);
  c.prefetch_batches = f.Get<int>("prefetch_batches", c.prefetch_batches);
  c.torch_threads = f.Get<int>("torch_threads", c.torch_threads);
  c.device = f.Get<std::string>("device", c.device);
  c.bf16_autocast = f.Get<bool>("bf16_autocast", c.bf16_autocast);
  c.log_every = f.Get<int>("log_every", c.log_every);
  c.checkpoint_every = f.Get<int>("checkpoint_every", c.checkpoint_every);
  c.export_dtype = f.Get<std::string>("export_dtype", c.export_dtype);
  c.expert_only = f.Get<bool>("expert_only", c.expert_only);
  c.cache_prefix = f.Get<bool>("cache_prefix", c.cache_prefix);
  FS_CHECK(c.steps > 0, f.Where("steps"), " must be > 0, got ", c.steps);
  FS_CHECK(c.batch_size > 0, f.Where("batch_size"), " must be > 0, got ", c.batch_size);
  FS_CHECK(c.workers > 0, f.Where("workers"), " must be > 0, got ", c.workers);
  FS_CHECK(c.prefetch_batches > 0, f.Where("prefetch_batches"), " must be > 0");
  FS_CHECK(c.log_every > 0, f.Where("log_every"), " must be > 0");
  FS_CHECK(c.checkpoint_every > 0, f.Where("checkpoint_every"), " must be > 0");
  FS_CHECK(c.device == "cpu" || c.device == "cuda" || c.device == "auto", f.Where("device"),
           ": expected cpu, cuda or auto, got '", c.device, "'");
  FS_CHECK(c.export_dtype == "f32" || c.export_dtype == "f16" || c.export_dtype == "bf16",
           f.Where("export_dtype"), ": expected f32, f16 or bf16, got '", c.export_dtype, "'");
  if (f.Has("data")) {
    YamlFields d = f.Child("data");
    d.RejectUnknown(
        {"paths", "max_tasks", "max_episodes_per_task", "held_out_episodes", "load_threads"});
    if (d.Has("paths")) c.data.paths = d.Get<std::vector<std::string>>("paths");
    c.data.max_tasks = d.Get<int>("max_tasks", c.data.max_tasks);
    c.data.max_episodes_per_task =
        d.Get<int>("max_episodes_per_task", c.data.max_episodes_per_task);
    c.data.held_out_episodes = d.Get<int>("held_out_episodes", c.data.held_out_episodes);
    c.data.load_threads = d.Get<int>("load_threads", c.data.load_threads);
    FS_CHECK(c.data.held_out_episodes >= 0, d.Where("held_out_episodes"), " must be >= 0");
    FS_CHECK(c.data.load_threads > 0, d.Where("load_threads"), " must be > 0");
  }
  if (f.Has("augment")) {
    YamlFields a = f.Child("augment");
    a.RejectUnknown({"enabled", "max_shift_px", "brightness", "contrast"});
    c.augment.enabled = a.Get<bool>("enabled", c.augment.enabled);
    c.augment.max_shift_px = a.Get<int>("max_shift_px", c.augment.max_shift_px);
    c.augment.brightness = a.Get<double>("brightness", c.augment.brightness);
    c.augment.contrast = a.Get<double>("contrast", c.augment.contrast);
    FS_CHECK(c.augment.max_shift_px >= 0, a.Where("max_shift_px"), " must be >= 0");
  }
  if (f.Has("optim")) {
    YamlFields o = f.Child("optim");
    o.RejectUnknown({"lr", "min_lr_ratio", "warmup_steps", "beta1", "beta2", "eps", "weight_decay",
                     "grad_clip_norm", "ema_decay", "flat"});
    c.optim.lr = o.Get<double>("lr", c.optim.lr);
    c.optim.min_lr_ratio = o.Get<double>("min_lr_ratio", c.optim.min_lr_ratio);
    c.optim.warmup_steps = o.Get<int>("warmup_steps", c.optim.warmup_steps);
    c.optim.beta1 = o.Get<double>("beta1", c.optim.beta1);
    c.optim.beta2 = o.Get<double>("beta2", c.optim.beta2);
    c.optim.eps = o.Get<double>("eps", c.optim.eps);
    c.optim.weight_decay = o.Get<double>("weight_decay", c.optim.weight_decay);
    c.optim.grad_clip_norm = o.Get<double>("grad_clip_norm", c.optim.grad_clip_norm);
    c.optim.ema_decay = o.Get<double>("ema_decay", c.optim.ema_decay);
    c.optim.flat = o.Get<bool>("flat", c.optim.flat);
    FS_CHECK(c.optim.lr > 0, o.Where("lr"), " must be > 0");
    FS_CHECK(c.optim.ema_decay >= 0 && c.optim.ema_decay < 1, o.Where("ema_decay"),
             " must be in [0, 1), got ", c.optim.ema_decay);
    FS_CHECK(c.optim.warmup_steps >= 0, o.Where("warmup_steps"), " must be >= 0");
  }
  if (f.Has("vlash")) {
    YamlFields v = f.Child("vlash");
    v.RejectUnknown({"max_offset"});
    c.max_offset = v.Get<int>("max_offset", c.max_offset);
    FS_CHECK(c.max_offset >= 0, v.Where("max_offset"), " must be >= 0");
  }
  if (f.Has("correction")) {
    YamlFields k = f.Child("correction");
    k.RejectUnknown({"delta_max", "train_vlm", "confidence_loss", "confidence_lambda",
                     "cache_hidden", "residual_mean", "train_reducer", "delta_tokens",
                     "future_state", "predicted_future"});
    c.delta_max = k.Get<int>("delta_max", c.delta_max);
    c.train_vlm = k.Get<bool>("train_vlm", c.train_vlm);
    c.train_reducer = k.Get<bool>("train_reducer", c.train_reducer);
    FS_CHECK(c.train_reducer || c.mode == TrainMode::kCorrectionStage1, k.Where("train_reducer"),
             ": applies to mode correction1 only (stage 2 never trains the reducer)");
    c.confidence_loss = k.Get<std::string>("confidence_loss", c.confidence_loss);
    c.confidence_lambda = k.Get<double>("confidence_lambda", c.confidence_lambda);
    c.cache_hidden = k.Get<bool>("cache_hidden", c.cache_hidden);
    c.residual_mean = k.Get<bool>("residual_mean", c.residual_mean);
    FS_CHECK(!c.residual_mean || c.mode == TrainMode::kCorrectionStage2, k.Where("residual_mean"),
             ": applies to mode correction2 only (stage 2 trains the head)");
    c.delta_tokens = k.Get<bool>("delta_tokens", c.delta_tokens);
    FS_CHECK(!c.delta_tokens || c.mode == TrainMode::kCorrectionStage1, k.Where("delta_tokens"),
             ": applies to mode correction1 only (stage 1 trains the expert)");
    c.future_state = k.Get<bool>("future_state", c.future_state);
    FS_CHECK(!c.future_state || c.mode == TrainMode::kCorrectionStage1, k.Where("future_state"),
             ": applies to mode correction1 only (stage 1 trains the expert)");
    c.predicted_future = k.Get<double>("predicted_future", c.predicted_future);
    FS_CHECK(c.predicted_future >= 0 && c.predicted_future <= 1, k.Where("predicted_future"),
             " must be in [0, 1], got ", c.predicted_future);
    FS_CHECK(c.predicted_future == 0 || c.mode == TrainMode::kCorrectionStage1,
             k.Where("predicted_future"), ": applies to mode correction1 only");
    FS_CHECK(c.predicted_future == 0 || !c.train_reducer, k.Where("predicted_future"),
             ": needs correction.train_reducer: false (the correction module was trained on "
             "init_from's reducer)");
    FS_CHECK(c.delta_max >= 1, k.Where("delta_max"), " must be >= 1");
    FS_CHECK(c.confidence_loss == "paper" || c.confidence_loss == "nll", k.Where("confidence_loss"),
             ": expected paper or nll, got '", c.confidence_loss, "'");
  }
  const bool correction =
      c.mode == TrainMode::kCorrectionStage1 || c.mode == TrainMode::kCorrectionStage2;
  FS_CHECK(!c.expert_only || c.mode == TrainMode::kBc || c.mode == TrainMode::kVlash,
           f.Where("expert_only"),
           ": applies to modes bc and vlash (stage 1 trains the expert "
           "and reducer by design, stage 2 the correction module)");
  if (c.cache_prefix) {
    const bool frozen = c.expert_only || (c.mode == TrainMode::kCorrectionStage1 && !c.train_vlm);
    FS_CHECK(c.mode != TrainMode::kCorrectionStage2, f.Where("cache_prefix"),
             ": stage 2 caches reducer(H) already (correction.cache_hidden)");
    FS_CHECK(frozen, f.Where("cache_prefix"),
             ": needs a frozen VLM (expert_only: true for bc / vlash; stage 1 with "
             "correction.train_vlm: false)");
    FS_CHECK(correction || !c.augment.enabled, f.Where("cache_prefix"),
             ": the cached frames are not augmented; set augment.enabled: false");
  }
  FS_CHECK(!correction || !c.init_from.empty(), path, ": mode ", TrainModeName(c.mode),
           " needs init_from (the previous stage's checkpoint directory)");
  return c;
}

std::string TrainConfigToYaml(const TrainConfig& c) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "run" << YAML::Value << c.run;
  e << YAML::Key << "mode" << YAML::Value << TrainModeName(c.mode);
  e << YAML::Key << "model_config" << YAML::Value << c.model_config;
  e << YAML::Key << "tokenizer_config" << YAML::Value << c.tokenizer_config;
  e << YAML::Key << "init_from" << YAML::Value << c.init_from;
  e << YAML::Key << "export_base" << YAML::Value << c.export_base;
  e << YAML::Key << "steps" << YAML::Value << c.steps;
  e << YAML::Key << "batch_size" << YAML::Value << c.batch_size;
  e << YAML::Key << "seed" << YAML::Value << c.seed;
  e << YAML::Key << "workers" << YAML::Value << c.workers;
  e << YAML::Key << "prefetch_batches" << YAML::Value << c.prefetch_batches;
  e << YAML::Key << "torch_threads" << YAML::Value << c.torch_threads;
  e << YAML::Key << "device" << YAML::Value << c.device;
  e << YAML::Key << "bf16_autocast" << YAML::Value << c.bf16_autocast;
  e << YAML::Key << "log_every" << YAML::Value << c.log_every;
  e << YAML::Key << "checkpoint_every" << YAML::Value << c.checkpoint_every;
  e << YAML::Key << "export_dtype" << YAML::Value << c.export_dtype;
  e << YAML::Key << "expert_only" << YAML::Value << c.expert_only;
  e << YAML::Key << "cache_prefix" << YAML::Value << c.cache_prefix;
  e << YAML::Key << "data" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "paths" << YAML::Value << c.data.paths;
  e << YAML::Key << "max_tasks" << YAML::Value << c.data.max_tasks;
  e << YAML::Key << "max_episodes_per_task" << YAML::Value << c.data.max_episodes_per_task;
  e << YAML::Key << "held_out_episodes" << YAML::Value << c.data.held_out_episodes;
  e << YAML::Key << "load_threads" << YAML::Value << c.data.load_threads;
  e << YAML::EndMap;
  e << YAML::Key << "augment" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "enabled" << YAML::Value << c.augment.enabled;
  e << YAML::Key << "max_shift_px" << YAML::Value << c.augment.max_shift_px;
  e << YAML::Key << "brightness" << YAML::Value << c.augment.brightness;
  e << YAML::Key << "contrast" << YAML::Value << c.augment.contrast;
  e << YAML::EndMap;
  e << YAML::Key << "optim" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "lr" << YAML::Value << c.optim.lr;
  e << YAML::Key << "min_lr_ratio" << YAML::Value << c.optim.min_lr_ratio;
  e << YAML::Key << "warmup_steps" << YAML::Value << c.optim.warmup_steps;
  e << YAML::Key << "beta1" << YAML::Value << c.optim.beta1;
  e << YAML::Key << "beta2" << YAML::Value << c.optim.beta2;
  e << YAML::Key << "eps" << YAML::Value << c.optim.eps;
  e << YAML::Key << "weight_decay" << YAML::Value << c.optim.weight_decay;
  e << YAML::Key << "grad_clip_norm" << YAML::Value << c.optim.grad_clip_norm;
  e << YAML::Key << "ema_decay" << YAML::Value << c.optim.ema_decay;
  e << YAML::Key << "flat" << YAML::Value << c.optim.flat;
  e << YAML::EndMap;
  e << YAML::Key << "vlash" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "max_offset" << YAML::Value << c.max_offset;
  e << YAML::EndMap;
  e << YAML::Key << "correction" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "delta_max" << YAML::Value << c.delta_max;
  e << YAML::Key << "train_vlm" << YAML::Value << c.train_vlm;
  e << YAML::Key << "train_reducer" << YAML::Value << c.train_reducer;
  e << YAML::Key << "confidence_loss" << YAML::Value << c.confidence_loss;
  e << YAML::Key << "confidence_lambda" << YAML::Value << c.confidence_lambda;
  e << YAML::Key << "cache_hidden" << YAML::Value << c.cache_hidden;
  e << YAML::Key << "residual_mean" << YAML::Value << c.residual_mean;
  e << YAML::Key << "delta_tokens" << YAML::Value << c.delta_tokens;
  e << YAML::Key << "future_state" << YAML::Value << c.future_state;
  e << YAML::Key << "predicted_future" << YAML::Value << c.predicted_future;
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace foresight::train
