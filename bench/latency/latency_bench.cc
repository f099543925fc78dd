#include "bench/latency/latency_bench.h"

#include <torch/version.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/error.h"
#include "core/paths.h"
#include "policy/engine/cpu_threads.h"
#include "policy/engine/device_timer.h"
#include "policy/engine/engine.h"
#include "policy/pi05/flow_matching.h"
#include "policy/pi05/pi05_policy.h"

namespace foresight::latency {
namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct RowSpec {
  std::string method;
  std::string profile_key;
  engine::EngineOptions opts;
  torch::ScalarType dtype;
};

// Naive, then each optimisation stacked in turn (the order of the issue), in `dtype`.
std::vector<RowSpec> StackedRows(torch::ScalarType dtype, bool cuda, bool alone) {
  std::vector<RowSpec> rows;
  engine::EngineOptions naive;
  rows.push_back({"Naive", "naive", naive, torch::kFloat});
  if (dtype == torch::kBFloat16) rows.push_back({"Naive bf16", "naive_bf16", naive, dtype});
  engine::EngineOptions o = engine::ParseEngineOptions("optimized:none", "bench");
  struct Step {
    const char* method;
    const char* key;
    bool engine::EngineOptions::*flag;
  };
  std::vector<Step> steps = {
      {"+Static shapes", "static_shapes", &engine::EngineOptions::static_shapes},
      {"+Static buffers", "static_buffers", &engine::EngineOptions::static_buffers},
      {"+Fused attention", "fused_attention", &engine::EngineOptions::fused_attention},
      {"+CUDA graphs", "cuda_graphs", &engine::EngineOptions::cuda_graphs},
      {"+Unrolled denoise", "optimized", &engine::EngineOptions::unroll}};
  for (const auto& s : steps) {
    if (!cuda && s.flag == &engine::EngineOptions::cuda_graphs) continue;  // no effect on the CPU
    o.*(s.flag) = true;
    rows.push_back({s.method, s.key, o, dtype});
  }
  if (alone) {
    for (const auto& s : steps) {
      if (!cuda && s.flag == &engine::EngineOptions::cuda_graphs) continue;
      engine::EngineOptions one = engine::ParseEngineOptions("optimized:none", "bench");
      one.*(s.flag) = true;
      if (s.flag == &engine::EngineOptions::cuda_graphs) one.static_buffers = true;
      rows.push_back({std::string(s.method).replace(0, 1, "Only "), "", one, dtype});
    }
  }
  return rows;
}

pi05::PrefixInputs MakeInputs(const pi05::Pi05Config& cfg, int valid_tokens) {
  torch::manual_seed(11);
  const int s = cfg.vision.image_size_px;
  pi05::PrefixInputs in;
  in.images = torch::rand({1, cfg.num_cameras, 3, s, s}) * 2 - 1;
  in.image_masks = torch::ones({1, cfg.num_cameras}, torch::kBool);
  in.tokens = torch::randint(3, cfg.vocab_size, {1, cfg.max_token_len}, torch::kLong);
  in.token_mask = torch::ones({1, cfg.max_token_len}, torch::kBool);
  const int pad = cfg.max_token_len - std::clamp(valid_tokens, 1, cfg.max_token_len);
  if (pad > 0) {
    in.token_mask.narrow(1, cfg.max_token_len - pad, pad).fill_(false);
    in.tokens.narrow(1, cfg.max_token_len - pad, pad).fill_(0);
  }
  return in;
}

// One row's engine and samples. Rows can be timed one after another (a dedicated GPU: peak
// memory per row) or interleaved, one repeat of every row per round (a shared CPU: load
// changes then hit every row alike instead of whichever row ran during a busy minute).
class RowRun {
 public:
  RowRun(const RowSpec& spec, pi05::Pi05Model model, const pi05::Pi05Config& cfg,
         const torch::Device& device, const LatencyBenchOptions& o)
      : spec_(spec),
        device_(device),
        engine_(engine::MakeEngine(model, spec.opts)),
        // Inputs start on the host each call: images/prompt/noise in, the chunk out.
        noise_(pi05::SeededNormal(1, {1, cfg.chunk_len, cfg.action_dim})),
        // One torch thread on the CPU: process CPU time = idle-core wall time.
        timer_(engine::MakeDeviceTimer(
            device, o.threads == 1 ? engine::CpuClock::kProcessCpu : engine::CpuClock::kWall)) {}

  void Warmup(const pi05::PrefixInputs& in, int steps, int n) {
    for (int i = 0; i < n; ++i) engine_->Infer(in, noise_, steps).to(torch::kCPU);
    engine::SyncDevice(device_);
  }

  // Stages one by one, then one full inference.
  void Repeat(const pi05::PrefixInputs& in, int steps) {
    timer_->Start();
    torch::Tensor img = engine_->Vision(in);
    vit_.push_back(timer_->StopMs());
    timer_->Start();
    pi05::PrefixCache prefix = engine_->Language(in, img);
    llm_.push_back(timer_->StopMs());
    timer_->Start();
    torch::Tensor a = engine_->Expert(prefix, noise_, steps).to(torch::kCPU);
    expert_.push_back(timer_->StopMs());
    timer_->Start();
    torch::Tensor b = engine_->Infer(in, noise_, steps).to(torch::kCPU);
    total_.push_back(timer_->StopMs());
  }

  LatencyRow Finish(double peak_gib) const {
    LatencyRow row;
    row.method = spec_.method;
    row.profile_key = spec_.profile_key;
    row.spec = engine::EngineSpec(spec_.opts);
    row.dtype = spec_.dtype == torch::kBFloat16 ? "bf16" : "fp32";
    row.vit_ms = Median(vit_);
    row.llm_ms = Median(llm_);
    row.expert_ms = Median(expert_);
    row.total_ms = Median(total_);
    row.total_min_ms = *std::min_element(total_.begin(), total_.end());
    row.peak_gib = peak_gib;
    row.notes = engine_->notes();
    std::printf("  %-22s %s  vit %8.2f  llm %8.2f  expert %8.2f  total %8.2f ms\n",
                row.method.c_str(), row.dtype.c_str(), row.vit_ms, row.llm_ms, row.expert_ms,
                row.total_ms);
    std::fflush(stdout);
    return row;
  }

 private:
  RowSpec spec_;
  torch::Device device_;
  std::unique_ptr<engine::Pi05Engine> engine_;
  torch::Tensor noise_;
  std::unique_ptr<engine::DeviceTimer> timer_;
  std::vector<double> vit_, llm_, expert_, total_;
};

double PeakGib(const torch::Device& device) {
  return static_cast<double>(engine::ReadDeviceMemory(device).peak_reserved) /
         (1024.0 * 1024.0 * 1024.0);
}

LatencyRow PythonRow(const std::string& path) {
  std::ifstream f(path);
  FS_CHECK(f.good(), "bench latency: cannot read --python-json ", path);
  nlohmann::json j = nlohmann::json::parse(f);
  LatencyRow row;
  row.method = "PyTorch eager (Python, " + j.value("torch", std::string("?")) + ")";
  row.spec = "python eager";
  row.dtype = j.value("dtype", std::string("bf16"));
  row.vit_ms = j.at("vit_ms").get<double>();
  row.llm_ms = j.at("llm_ms").get<double>();
  row.expert_ms = j.at("expert_ms").get<double>();
  row.total_ms = j.at("total_ms").get<double>();
  row.peak_gib = j.value("peak_gib", 0.0);
  row.notes = "bench/latency/pytorch_eager.py, same shapes, " + j.value("note", std::string(""));
  return row;
}

void WriteFile(const std::string& path, const std::string& text) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream f(path);
  FS_CHECK(f.good(), "bench latency: cannot write ", path);
  f << text;
}

}  // namespace

LatencyReport RunLatencyBench(const LatencyBenchOptions& o) {
  FS_CHECK(o.repeats >= 1 && o.warmup >= 0 && o.threads >= 1,
           "bench latency: --repeats and --threads must be >= 1, --warmup >= 0");
  pi05::Pi05Config cfg = pi05::LoadPi05Config(RepoPath(o.config));
  if (o.prompt_len > 0) cfg.max_token_len = o.prompt_len;
  if (o.num_cameras > 0) cfg.num_cameras = o.num_cameras;
  const int steps = o.steps > 0 ? o.steps : cfg.num_denoise_steps;
  const pi05::DeviceOptions dev = pi05::ParseDeviceOptions(o.device, "fp32", "bench latency");
  const bool cuda = dev.device.is_cuda();
  // CPU rows time one torch thread; on CUDA the host threads only feed the launches.
  if (!cuda) engine::SetCpuThreads(o.threads);
  const std::string dtype_name = o.dtype == "auto" ? (cuda ? "bf16" : "fp32") : o.dtype;
  const torch::ScalarType dtype =
      pi05::ParseDeviceOptions("cpu", dtype_name, "bench latency --dtype").dtype;

  LatencyReport r;
  r.device_name = engine::DeviceName(dev.device);
  r.title = "pi0.5 inference latency: " + cfg.name + " on " + r.device_name;
  r.machine_note = o.machine_note;
  r.command = o.command;
  pi05::PrefixInputs in = MakeInputs(cfg, o.valid_prompt_tokens);
  const int valid = in.token_mask.sum().item<int>();
  r.setup.push_back(
      "config `" + o.config + "` (" + cfg.name + "), random weights, batch 1, " +
      std::to_string(cfg.num_cameras) + " cameras at " + std::to_string(cfg.vision.image_size_px) +
      "^2, prompt padded to " + std::to_string(cfg.max_token_len) + " tokens (" +
      std::to_string(valid) + " real), chunk " + std::to_string(cfg.chunk_len) + " x " +
      std::to_string(cfg.action_dim) + ", " + std::to_string(steps) + " denoising steps");
  r.setup.push_back(
      "libtorch " + std::string(TORCH_VERSION) + ", " +
      (cuda ? std::string("CUDA events per stage")
       : o.threads == 1
           ? std::string("process CPU time per stage (1 torch thread: the wall "
                         "time on an idle core)")
           : "steady clock per stage, " + std::to_string(o.threads) + " torch threads") +
      "; median of " + std::to_string(o.repeats) + " runs after " + std::to_string(o.warmup) +
      " warm-up runs; each repeat times the stages one by one, then one full inference" +
      (cuda ? std::string("; rows one after another")
            : std::string("; rows interleaved (one repeat of every row per round)")));
  std::printf("%s\n", r.title.c_str());

  // Weights are initialised once on the CPU in fp32 (by the constructor, seed 0) and moved; bf16
  // rows convert in place.
  pi05::Pi05Model model(cfg);
  if (o.seed != 0) model->InitParameters({o.seed, /*faithful=*/true});  // ctor used seed 0
  model->to(dev.device, torch::kFloat);
  model->eval();
  torch::InferenceMode guard;
  const std::vector<RowSpec> specs = StackedRows(dtype, cuda, o.alone);
  if (cuda) {
    torch::ScalarType current = torch::kFloat;
    for (const RowSpec& spec : specs) {
      if (spec.dtype != current) {
        model->to(spec.dtype);
        current = spec.dtype;
      }
      RowRun run(spec, model, cfg, dev.device, o);
      run.Warmup(in, steps, o.warmup);
      engine::ResetPeakMemory(dev.device);
      for (int i = 0; i < o.repeats; ++i) run.Repeat(in, steps);
      r.rows.push_back(run.Finish(PeakGib(dev.device)));
    }
  } else {
    FS_CHECK(dtype == torch::kFloat, "bench latency: the CPU rows run in fp32 (--dtype fp32)");
    std::vector<std::unique_ptr<RowRun>> runs;
    for (const RowSpec& spec : specs) {
      runs.push_back(std::make_unique<RowRun>(spec, model, cfg, dev.device, o));
      runs.back()->Warmup(in, steps, o.warmup);
    }
    for (int i = 0; i < o.repeats; ++i) {
      for (auto& run : runs) run->Repeat(in, steps);
    }
    for (const auto& run : runs) r.rows.push_back(run->Finish(0.0));
  }
  r.baseline_row = dtype == torch::kBFloat16 ? 1 : 0;
  if (!o.python_json.empty()) r.rows.push_back(PythonRow(o.python_json));
  r.floor_dtype = dtype == torch::kBFloat16 ? "bf16" : "fp32";
  r.cost = EstimateCost(cfg, cfg.max_token_len, steps, dtype == torch::kBFloat16 ? 2 : 4);
  r.rates = MeasureRates(dev.device, dtype);
  const std::string md = LatencyMarkdown(r);
  std::printf("\n%s", md.c_str());
  if (!o.out.empty()) {
    WriteFile(o.out, md);
    std::printf("wrote %s\n", o.out.c_str());
  }
  if (!o.profile_out.empty()) {
    const std::string id =
        o.profile_id.empty() ? std::filesystem::path(o.profile_out).stem().string() : o.profile_id;
    WriteFile(o.profile_out, DeviceProfileYaml(r, id));
    std::printf("wrote %s\n", o.profile_out.c_str());
  }
  return r;
}

}  // namespace foresight::latency
