// Loading a large checkpoint must not double memory: tensors are copied one at a time from the
// mapping into the module, and each tensor's file pages are dropped after its copy.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "policy/weights/module_loader.h"
#include "tests/policy_io/test_util.h"
#include "tests/policy_io/tiny_pi_module.h"

namespace foresight::weights {
namespace {

// kB from /proc/self/status ("VmHWM", "VmRSS").
long StatusKb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  }
  return -1;
}

// Resets VmHWM to the current RSS (Linux >= 4.0).
void ResetPeak() { std::ofstream("/proc/self/clear_refs") << "5"; }

std::shared_ptr<testing_util::Node> Big(int tensors, int64_t rows) {
  auto m = std::make_shared<testing_util::Node>();
  auto list = m->Add("layers", torch::nn::ModuleList());
  for (int i = 0; i < tensors; ++i) {
    auto l = std::make_shared<testing_util::Node>();
    l->register_parameter("weight", torch::full({rows, 1024}, static_cast<float>(i)));
    list->push_back(l);
  }
  return m;
}

TEST(LoaderMemoryTest, PeakRssGrowsByLessThanOneTensorPerLoad) {
  constexpr int kTensors = 8;
  constexpr int64_t kRows = 16 * 1024;  // 64 MiB per f32 tensor, 512 MiB in all
  const std::string path = testing_util::TempPath("big.safetensors");
  auto t0 = std::chrono::steady_clock::now();
  SaveModule(*Big(kTensors, kRows), path);
  auto t1 = std::chrono::steady_clock::now();
  auto dst = Big(kTensors, kRows);
  {
    torch::NoGradGuard g;
    for (auto& p : dst->parameters()) p.zero_();  // touch every page before measuring
  }
  ResetPeak();
  const long before_kb = StatusKb("VmRSS");
  auto t2 = std::chrono::steady_clock::now();
  const LoadReport r = LoadCheckpoint(*dst, path);
  auto t3 = std::chrono::steady_clock::now();
  const long peak_growth_mb = (StatusKb("VmHWM") - before_kb) / 1024;
  // For comparison (informational): keeping the pages mapped.
  LoadOptions keep;
  keep.release_pages = false;
  ResetPeak();
  const long before_keep_kb = StatusKb("VmRSS");
  LoadCheckpoint(*dst, path, std::nullopt, keep);
  const long keep_growth_mb = (StatusKb("VmHWM") - before_keep_kb) / 1024;
  std::remove(path.c_str());
  EXPECT_EQ(r.loaded_tensors, kTensors);
  EXPECT_EQ(dst->named_parameters()["layers.5.weight"][7][9].item<float>(), 5.0f);
  // 512 MiB of file data passed through; only about one tensor's pages may be resident at once.
  EXPECT_LT(peak_growth_mb, 160) << "peak RSS grew by " << peak_growth_mb << " MiB";
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  std::printf(
      "512 MiB f32 checkpoint: save %.0f ms, load %.0f ms, peak RSS growth %ld MiB "
      "(%ld MiB without releasing pages)\n",
      ms(t0, t1), ms(t2, t3), peak_growth_mb, keep_growth_mb);
}

}  // namespace
}  // namespace foresight::weights
