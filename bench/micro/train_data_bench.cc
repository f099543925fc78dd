// Google Benchmark: how fast one data worker makes training batches (policy/train/batch_maker.h)
// for configs/train/bc_small.yaml at a given batch size. Items = samples, so "items_per_second"
// times the config's worker count is the ceiling the loader puts on a run's samples/s: compare it
// with the samples_per_s a GPU run logs to tell a loader-bound run from a step-bound one.
// The episodes are synthetic (random 128 px images, 150 frames), as the cost per sample depends
// only on the image size and the augmentation.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "bench/micro/synthetic_demos.h"
#include "core/paths.h"
#include "policy/pi05/config.h"
#include "policy/text/tokenizer_config.h"
#include "policy/train/batch_maker.h"
#include "policy/train/train_config.h"

namespace foresight::train {
namespace {

void BM_MakeBatch(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  TrainConfig cfg = LoadTrainConfig(RepoPath("configs/train/bc_small.yaml"),
                                    {"batch_size=" + std::to_string(batch)});
  const pi05::Pi05Config model = pi05::LoadPi05Config(RepoPath(cfg.model_config));
  const text::TokenizerConfig tok = text::LoadTokenizerConfig(RepoPath(cfg.tokenizer_config));
  static const InMemoryDemoSource* source = new InMemoryDemoSource(SyntheticDemos(8, 150, 128));
  std::vector<int> eps = TrainEpisodes(*source, 0);
  const auto stats = ComputeDemoNormStats(*source, eps);
  BatchMaker maker(*source, eps, cfg, model, stats, tok);
  std::int64_t step = 0;
  for (auto _ : state) benchmark::DoNotOptimize(maker.Make(step++));
  state.SetItemsProcessed(state.iterations() * batch);
}
BENCHMARK(BM_MakeBatch)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foresight::train

BENCHMARK_MAIN();
