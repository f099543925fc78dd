// Google Benchmark: training throughput of configs/train/bc_small.yaml (the small pi0.5, BC) by
// optimizer (optim.flat: the one-buffer AdamW against torch::optim::AdamW's loop over tensors)
// and batch size, on the CUDA device when there is one (bf16 autocast, as the config), else the
// CPU. Each run is one `Train` of 40 steps on synthetic demos; the counters are the last
// 20 steps' (after the first 20 have warmed the allocator and the loader):
//   samples_per_s, ms_per_step.
// The benchmark's own time includes building the model and exporting it: read the counters.
// Workers: FS_BENCH_WORKERS (default: the config's 14 on a GPU, 1 on the CPU).
// BM_OptimizerStep times the optimizer alone (clip, AdamW step, EMA) on the small model's
// trainable tensors with random gradients: the fixed per-step cost that a batch does not
// amortise, by implementation.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "bench/micro/synthetic_demos.h"
#include "core/paths.h"
#include "policy/pi05/config.h"
#include "policy/pi05/pi05_model.h"
#include "policy/train/optimizer.h"
#include "policy/train/train_config.h"
#include "policy/train/trainer.h"

namespace foresight::train {
namespace {

void BM_TrainStep(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  const bool flat = state.range(1) != 0;
  const bool cuda = torch::cuda::is_available();
  const char* w = std::getenv("FS_BENCH_WORKERS");
  const std::string workers = w != nullptr ? w : (cuda ? "14" : "1");
  const TrainConfig cfg =
      LoadTrainConfig(RepoPath("configs/train/bc_small.yaml"),
                      {"steps=40", "log_every=20", "checkpoint_every=100000", "workers=" + workers,
                       "batch_size=" + std::to_string(batch),
                       std::string("optim.flat=") + (flat ? "true" : "false")});
  static const InMemoryDemoSource* source = new InMemoryDemoSource(SyntheticDemos(8, 150, 128));
  const auto dir = std::filesystem::temp_directory_path() / "foresight_train_step_bench";
  RunSummary s;
  for (auto _ : state) {
    RemoveTree(dir.string());
    RunOptions o;
    o.out_dir = dir.string();
    o.progress = false;
    o.command_line = "train_step_bench";
    s = Train(cfg, *source, o);
  }
  RemoveTree(dir.string());
  state.counters["samples_per_s"] = s.samples_per_s;
  state.counters["ms_per_step"] = s.samples_per_s > 0 ? 1e3 * batch / s.samples_per_s : 0;
  state.SetLabel(std::string(cuda ? "cuda" : "cpu") + (flat ? " flat" : " per-tensor"));
}
// {batch, flat}, the largest batch first (a GPU call cut short keeps the most telling pair);
// on the CPU filter for the small one: --benchmark_filter='BM_TrainStep/8/'.
BENCHMARK(BM_TrainStep)
    ->ArgsProduct({{256, 64, 8}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_OptimizerStep(benchmark::State& state) {
  const bool flat = state.range(0) != 0;
  const torch::Device device = torch::cuda::is_available() ? torch::kCUDA : torch::kCPU;
  const TrainConfig cfg = LoadTrainConfig(RepoPath("configs/train/bc_small.yaml"),
                                          {std::string("optim.flat=") + (flat ? "true" : "false")});
  pi05::Pi05Model model(pi05::LoadPi05Config(RepoPath(cfg.model_config)));
  model->to(device);
  std::vector<torch::Tensor> params = model->parameters();
  for (auto& p : params) {
    p.set_requires_grad(true);
    p.mutable_grad() = torch::randn_like(p);
  }
  std::unique_ptr<Optimizer> opt = MakeOptimizer(cfg.optim, params);
  if (flat) {  // the flat optimizer's gradients are its own buffer: fill it
    torch::NoGradGuard ng;
    for (auto& p : params) p.grad().normal_();
  }
  auto sync = [&] {
    if (device.is_cuda()) torch::cuda::synchronize();
  };
  sync();
  for (auto _ : state) {
    torch::Tensor n = opt->ClipGradNorm(cfg.optim.grad_clip_norm);
    opt->Step(1e-4);
    opt->UpdateEma(0.999);
    sync();
  }
  state.counters["tensors"] = static_cast<double>(params.size());
  state.SetLabel(std::string(device.is_cuda() ? "cuda" : "cpu") + (flat ? " flat" : " per-tensor"));
}
BENCHMARK(BM_OptimizerStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foresight::train

BENCHMARK_MAIN();
