// `foresight model ...`: inspect and time the pi0.5 model.
//   model info --config X         parameter counts per component (from the config; no allocation)
//   model forward --config X      times EncodePrefix + Denoise (+ PredictFuture) on random weights
//                 [--device cpu|cuda] [--dtype fp32|bf16]
//   model dump-parity --config X  writes weights/inputs/outputs for policy/parity/parity.py
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/error.h"
#include "core/paths.h"
#include "core/rng.h"

#if defined(FORESIGHT_WITH_PI05)
#include "policy/engine/cpu_threads.h"
#include "policy/parity/parity_dump.h"
#include "policy/pi05/config.h"
#include "policy/pi05/param_count.h"
#include "policy/pi05/pi05_policy.h"
#endif

namespace foresight::app {
namespace {

#if defined(FORESIGHT_WITH_PI05)

struct ModelOptions {
  std::string config = "configs/model/small.yaml";
  int threads = 1;
  int repeats = 20;
  int warmup = 3;
  int batch = 1;
  std::uint64_t seed = 0;
  bool future = false;
  bool rtc = false;
  std::string device = "cpu";
  std::string dtype = "fp32";
  std::string engine = "naive";
  std::string out = "out/parity/parity_dump.safetensors";
  std::string parity_config = "configs/model/parity.yaml";
};

void PrintInfo(const ModelOptions& o) {
  const std::string path = RepoPath(o.config);
  pi05::Pi05Config cfg = pi05::LoadPi05Config(path);
  pi05::ParameterCounts p = pi05::CountParameters(cfg);
  auto row = [](const char* name, std::int64_t n) {
    std::printf("  %-34s %15lld  (%9.3f M)\n", name, static_cast<long long>(n), n / 1e6);
  };
  std::printf("model config %s (%s)\n", cfg.name.c_str(), path.c_str());
  std::printf("  prefix: %d cameras x %d tokens + %d text tokens; chunk %d x %d, %d steps\n",
              cfg.num_cameras, cfg.vision.num_patches(), cfg.max_token_len, cfg.chunk_len,
              cfg.action_dim, cfg.num_denoise_steps);
  row("vision (SigLIP ViT)", p.vision);
  row("projector", p.projector);
  row("vlm (Gemma, incl. embedding)", p.vlm);
  row("  of which token embedding", p.vlm_embedding);
  row("action expert (adaRMS Gemma)", p.expert);
  row("action/time projections", p.projections);
  row("pi0.5 total", p.pi05_total());
  row("correction module", p.correction);
  row("total", p.pi05_total() + p.correction);
}

// CPU time of the calling process in ms: with one torch thread it is what the wall time would be
// on an idle core, so it stays meaningful on a shared, oversubscribed machine.
double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void RunForward(const ModelOptions& o) {
  pi05::Pi05Config cfg = pi05::LoadPi05Config(RepoPath(o.config));
  FS_CHECK(o.threads >= 1 && o.repeats >= 1 && o.warmup >= 0 && o.batch >= 1,
           "model forward: --threads, --repeats and --batch must be >= 1, --warmup >= 0");
  engine::SetCpuThreads(o.threads);
  pi05::DeviceOptions dev = pi05::ParseDeviceOptions(o.device, o.dtype, "model forward");
  dev.engine = engine::ParseEngineOptions(o.engine, "model forward --engine");
  const bool cuda = dev.device.is_cuda();
  auto policy = pi05::MakeRandomPi05Policy(cfg, o.seed, dev);
  FS_CHECK(!o.future || policy->capabilities().future_correction,
           "model forward --future: config has correction.enabled = false");
  Observation obs;
  for (ImageU8* img : {&obs.agentview, &obs.wrist}) {
    img->width = img->height = cfg.vision.image_size_px;
    img->pixels.assign(static_cast<size_t>(img->width) * img->height * 3, 0);
    Rng rng(7);
    for (auto& px : img->pixels) px = static_cast<std::uint8_t>(rng.Below(256));
  }
  const std::string prompt = "put the black bowl on the plate";
  InpaintGuidance guidance;
  guidance.target.assign(cfg.chunk_len, NoOpAction());
  guidance.weights = pi05::RtcPrefixWeights(3, 3, cfg.chunk_len, pi05::RtcSchedule::kExp);
  // CUDA work is asynchronous: synchronise at every region boundary so the wall-clock split is
  // real. Policy calls already block on their CPU copies, but the prefix one does not.
  auto sync = [cuda, &dev] {
    if (cuda) torch::cuda::synchronize(dev.device.index());
  };
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  std::vector<double> t_prefix, t_denoise, t_future, t_total, cpu_prefix, cpu_denoise, cpu_total;
  for (int i = 0; i < o.warmup + o.repeats; ++i) {
    sync();
    const double c0 = ProcessCpuMs();
    const auto t0 = Clock::now();
    std::vector<std::unique_ptr<PrefixState>> prefixes = policy->EncodePrefixBatch(
        std::vector<const Observation*>(o.batch, &obs), std::vector<std::string>(o.batch, prompt));
    const PrefixState* prefix = prefixes[0].get();
    sync();
    const auto t1 = Clock::now();
    const double c1 = ProcessCpuMs();
    std::vector<const PrefixState*> rows;
    for (const auto& p : prefixes) rows.push_back(p.get());
    std::vector<FuturePrediction> fut;
    if (o.future) {
      fut = policy->PredictFutureBatch(
          rows, std::vector<Proprio>(o.batch, obs.proprio),
          std::vector<ActionChunk>(o.batch, ActionChunk(3, NoOpAction())));
    }
    sync();
    const auto t2 = Clock::now();
    const double c2 = ProcessCpuMs();
    std::vector<DenoiseRequest> reqs(o.batch);
    for (int b = 0; b < o.batch; ++b) {
      reqs[b].noise_seed = static_cast<std::uint64_t>(i * o.batch + b);
      reqs[b].num_steps = cfg.num_denoise_steps;
      reqs[b].future = o.future ? fut[b].tokens.get() : nullptr;
      reqs[b].guidance = o.rtc ? &guidance : nullptr;
    }
    const ActionChunk chunk =
        o.batch == 1 ? policy->Denoise(*prefix, reqs[0]) : policy->DenoiseBatch(rows, reqs)[0];
    sync();
    const auto t3 = Clock::now();
    const double c3 = ProcessCpuMs();
    FS_CHECK(static_cast<int>(chunk.size()) == cfg.chunk_len, "bad chunk length");
    if (i < o.warmup) continue;
    t_prefix.push_back(ms(t0, t1));
    t_future.push_back(ms(t1, t2));
    t_denoise.push_back(ms(t2, t3));
    t_total.push_back(ms(t0, t3));
    cpu_prefix.push_back(c1 - c0);
    cpu_denoise.push_back(c3 - c2);
    cpu_total.push_back(c3 - c0);
  }
  std::printf(
      "model %s on %s (%s, engine %s): %d thread(s), %d repeats after %d warm-up, "
      "%d denoise steps%s%s, batch %d (times are per batch)\n",
      cfg.name.c_str(), dev.device.str().c_str(), dev.dtype == torch::kBFloat16 ? "bf16" : "fp32",
      engine::EngineSpec(dev.engine).c_str(), o.threads, o.repeats, o.warmup, cfg.num_denoise_steps,
      o.future ? ", with future tokens" : "", o.rtc ? ", RTC-guided" : "", o.batch);
  auto line = [](const char* n, const std::vector<double>& v) {
    std::printf("  %-26s median %8.2f ms   min %8.2f ms\n", n, Median(v),
                *std::min_element(v.begin(), v.end()));
  };
  line("EncodePrefix (ViT + VLM)", t_prefix);
  if (o.future) line("PredictFuture", t_future);
  line("Denoise (expert x steps)", t_denoise);
  line("total inference", t_total);
  if (cuda) return;  // CPU time only measures the host thread's waiting there
  std::printf("  process CPU time (= idle-core wall time with 1 thread):\n");
  line("EncodePrefix CPU", cpu_prefix);
  line("Denoise CPU", cpu_denoise);
  line("total inference CPU", cpu_total);
}

#endif  // FORESIGHT_WITH_PI05

void AddModelCommand(CLI::App& root) {
  CLI::App* cmd = root.add_subcommand("model", "Inspect and time the pi0.5 model");
  cmd->require_subcommand(1);
#if defined(FORESIGHT_WITH_PI05)
  auto opts = std::make_shared<ModelOptions>();
  CLI::App* info = cmd->add_subcommand("info", "Parameter counts per component");
  info->add_option("--config", opts->config, "Model config YAML")->capture_default_str();
  info->callback([opts] { PrintInfo(*opts); });
  CLI::App* fwd = cmd->add_subcommand("forward", "Time one full inference on random weights");
  fwd->add_option("--config", opts->config, "Model config YAML")->capture_default_str();
  fwd->add_option("--threads", opts->threads, "torch intra-op threads")->capture_default_str();
  fwd->add_option("--repeats", opts->repeats, "Timed repetitions")->capture_default_str();
  fwd->add_option("--warmup", opts->warmup, "Untimed warm-up repetitions")->capture_default_str();
  fwd->add_option("--seed", opts->seed, "Weight seed")->capture_default_str();
  fwd->add_option("--batch", opts->batch, "Observations per call (batched policy calls)")
      ->capture_default_str();
  fwd->add_flag("--future", opts->future,
                "Also run the correction module; denoise with its tokens");
  fwd->add_flag("--rtc", opts->rtc, "RTC-guided denoising (one VJP per step)");
  fwd->add_option("--device", opts->device, "cpu, cuda or cuda:N")->capture_default_str();
  fwd->add_option("--dtype", opts->dtype, "fp32 (float32) or bf16 (bfloat16)")
      ->capture_default_str();
  fwd->add_option("--engine", opts->engine,
                  "naive | optimized | optimized:<switches> (policy/engine/engine_options.h)")
      ->capture_default_str();
  fwd->callback([opts] { RunForward(*opts); });
  CLI::App* dump = cmd->add_subcommand("dump-parity", "Write the parity-check file for parity.py");
  dump->add_option("--config", opts->parity_config, "Model config YAML")->capture_default_str();
  dump->add_option("--out", opts->out, "Output safetensors path")->capture_default_str();
  dump->add_option("--seed", opts->seed, "Weight seed")->capture_default_str();
  dump->callback([opts] {
    parity::DumpParity(pi05::LoadPi05Config(RepoPath(opts->parity_config)), opts->seed, opts->out);
    std::printf("wrote %s\n", opts->out.c_str());
  });
#else
  cmd->callback(
      [] { throw Error("model: this build has no libtorch (FORESIGHT_WITH_TORCH=OFF)"); });
#endif
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddModelCommand);

}  // namespace foresight::app
