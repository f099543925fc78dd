// Pi05Policy on other devices and dtypes: bf16 on the CPU against fp32, and CUDA against the CPU
// (GTEST_SKIP when CUDA is unavailable, e.g. the Debian libtorch build).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/paths.h"
#include "core/rng.h"
#include "policy/pi05/flow_matching.h"
#include "policy/pi05/pi05_policy.h"
#include "tests/policy_model/test_util.h"

namespace foresight::pi05 {
namespace {

Observation Obs(int seed = 1) { return testing::RandomObservation(seed); }

// The tiny config with every parameter random (so time, future tokens and inputs all matter),
// built identically on the CPU in fp32 and then moved to `dev`.
std::unique_ptr<Pi05Policy> TinyPolicy(const DeviceOptions& dev) {
  Pi05Config cfg = LoadPi05Config(RepoPath("configs/model/tiny.yaml"));
  cfg.init_std = 0.1;
  auto p = MakeRandomPi05Policy(cfg, 3, dev);
  p->model()->InitParameters({3, /*faithful=*/false});  // copies CPU fp32 values into `dev`
  return p;
}

// Everything the policy returns for one observation: plain, future-conditioned and RTC-guided
// actions and the correction confidence. Actions are stored minus the initial noise (7 env dims,
// flattened; the built-in normaliser is the identity), i.e. the model's own contribution -∫v dt,
// so relative errors are not diluted by the noise every device shares.
struct Outputs {
  std::vector<double> plain, future, rtc, other_obs;
  double confidence = 0.0;
};

constexpr std::uint64_t kNoiseSeed = 42;

std::vector<double> Flat(const ActionChunk& c) {
  const int chunk = static_cast<int>(c.size());
  torch::Tensor noise = SeededNormal(kNoiseSeed, {1, chunk, 32});
  std::vector<double> out;
  for (int i = 0; i < chunk; ++i) {
    for (int j = 0; j < kActionDim; ++j) out.push_back(c[i][j] - noise[0][i][j].item<double>());
  }
  return out;
}

Outputs RunAll(Pi05Policy& policy) {
  Outputs o;
  const Observation obs = Obs();
  auto prefix = policy.EncodePrefix(obs, "pick up the bowl");
  DenoiseRequest req;
  req.noise_seed = kNoiseSeed;
  o.plain = Flat(policy.Denoise(*prefix, req));
  FuturePrediction fut = policy.PredictFuture(*prefix, obs.proprio, ActionChunk(3, NoOpAction()));
  o.confidence = fut.confidence;
  DenoiseRequest freq = req;
  freq.future = fut.tokens.get();
  o.future = Flat(policy.Denoise(*prefix, freq));
  InpaintGuidance g;
  g.target.assign(6, NoOpAction());
  g.weights = RtcPrefixWeights(2, 2, 6, RtcSchedule::kExp);
  g.max_weight = 5.0;
  DenoiseRequest rreq = req;
  rreq.guidance = &g;
  o.rtc = Flat(policy.Denoise(*prefix, rreq));
  o.other_obs = Flat(policy.Denoise(*policy.EncodePrefix(Obs(5), "open the drawer"), req));
  return o;
}

double MaxAbs(const std::vector<double>& a) {
  double m = 0.0;
  for (double x : a) m = std::max(m, std::abs(x));
  return m;
}

// max |a - b| / max |b|
double RelErr(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m / std::max(MaxAbs(b), 1e-30);
}

// Compares `got` against the fp32 CPU reference `ref`. Each error must also be well below the
// effect of the input it tests (observation, future tokens, guidance), so agreement is not just
// "both are mostly the same noise".
void ExpectClose(const Outputs& got, const Outputs& ref, double tol, const char* what) {
  const double s_obs = RelErr(ref.other_obs, ref.plain);
  const double s_future = RelErr(ref.future, ref.plain);
  const double s_rtc = RelErr(ref.rtc, ref.plain);
  const double e_plain = RelErr(got.plain, ref.plain);
  const double e_future = RelErr(got.future, ref.future);
  const double e_rtc = RelErr(got.rtc, ref.rtc);
  const double e_obs = RelErr(got.other_obs, ref.other_obs);
  const double e_conf =
      std::abs(got.confidence - ref.confidence) / std::max(std::abs(ref.confidence), 1.0);
  std::printf(
      "%s: rel. error plain %.3e future %.3e rtc %.3e other obs %.3e confidence %.3e | effect of "
      "observation %.3e future %.3e rtc %.3e\n",
      what, e_plain, e_future, e_rtc, e_obs, e_conf, s_obs, s_future, s_rtc);
  EXPECT_GT(s_obs, 1e-3) << what << ": the observation barely changes the actions";
  EXPECT_GT(s_future, 1e-3) << what << ": future tokens barely change the actions";
  EXPECT_GT(s_rtc, 1e-3) << what << ": guidance barely changes the actions";
  for (double e : {e_plain, e_future, e_rtc, e_obs, e_conf}) EXPECT_LT(e, tol) << what;
  EXPECT_LT(std::max(e_plain, e_obs), 0.5 * s_obs) << what;
  EXPECT_LT(e_future, 0.5 * s_future) << what;
  EXPECT_LT(e_rtc, 0.5 * s_rtc) << what;
}

TEST(DeviceOptionsTest, ParsesAndRejects) {
  DeviceOptions d = ParseDeviceOptions("cpu", "bf16", "test");
  EXPECT_TRUE(d.device.is_cpu());
  EXPECT_EQ(d.dtype, torch::kBFloat16);
  EXPECT_EQ(ParseDeviceOptions("cpu", "float32", "test").dtype, torch::kFloat);
  EXPECT_EQ(ParseDeviceOptions("cpu", "fp32", "test").dtype, torch::kFloat);
  EXPECT_EQ(ParseDeviceOptions("cpu", "bfloat16", "test").dtype, torch::kBFloat16);
  EXPECT_THROW(ParseDeviceOptions("gpu", "fp32", "test"), Error);
  EXPECT_THROW(ParseDeviceOptions("cpu", "fp16", "test"), Error);
  EXPECT_THROW(ParseDeviceOptions("cuda:x", "fp32", "test"), Error);
  if (!torch::cuda::is_available()) {
    EXPECT_THROW(ParseDeviceOptions("cuda", "fp32", "test"), Error);
  } else {
    EXPECT_TRUE(ParseDeviceOptions("cuda", "fp32", "test").device.is_cuda());
    EXPECT_THROW(ParseDeviceOptions("cuda:99", "fp32", "test"), Error);
  }
}

// A bad dtype is reported under the dtype field, not the device field.
TEST(DeviceOptionsTest, BadDtypeNamesTheDtypeField) {
  try {
    ParseDeviceOptions("cpu", "fp16", "cfg.yaml: policy.config.device",
                       "cfg.yaml: policy.config.dtype");
    FAIL() << "fp16 was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("policy.config.dtype: bad dtype 'fp16'"), std::string::npos) << m;
    EXPECT_EQ(m.find("policy.config.device"), std::string::npos) << m;
  }
}

TEST(PolicyDeviceTest, ParametersFollowDeviceAndDtype) {
  auto p = TinyPolicy({torch::kCPU, torch::kBFloat16});
  for (const auto& t : p->model()->parameters()) EXPECT_EQ(t.scalar_type(), torch::kBFloat16);
  auto prefix = p->EncodePrefix(Obs(), "x");
  const auto& cache = dynamic_cast<const Pi05PrefixState&>(*prefix).cache;
  EXPECT_EQ(cache.kv[0].k.scalar_type(), torch::kBFloat16);
}

TEST(PolicyDeviceTest, Bf16OnCpuCloseToFp32) {
  auto ref_policy = TinyPolicy({torch::kCPU, torch::kFloat});
  auto bf_policy = TinyPolicy({torch::kCPU, torch::kBFloat16});
  const Outputs ref = RunAll(*ref_policy);
  const Outputs bf = RunAll(*bf_policy);
  // bf16 keeps 8 mantissa bits (~4e-3 per rounding); a loose bound over the whole pipeline.
  ExpectClose(bf, ref, 5e-2, "cpu bf16 vs cpu fp32");
  // Deterministic in bf16 too.
  EXPECT_EQ(RunAll(*bf_policy).plain, bf.plain);
}

TEST(PolicyDeviceTest, Fp64OnCpuMatchesFp32) {
  auto ref_policy = TinyPolicy({torch::kCPU, torch::kFloat});
  auto dp = TinyPolicy({torch::kCPU, torch::kDouble});
  ExpectClose(RunAll(*dp), RunAll(*ref_policy), 1e-4, "cpu fp64 vs cpu fp32");
}

class CudaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!torch::cuda::is_available()) GTEST_SKIP() << "CUDA not available";
    // cuDNN convolutions (SigLIP patch embedding) default to TF32 on Ampere+; fp32 parity needs
    // full-precision fp32.
    at::globalContext().setAllowTF32CuDNN(false);
    at::globalContext().setAllowTF32CuBLAS(false);
  }
};

TEST_F(CudaTest, Fp32MatchesCpu) {
  auto cpu = TinyPolicy({torch::kCPU, torch::kFloat});
  auto gpu = TinyPolicy({torch::kCUDA, torch::kFloat});
  EXPECT_TRUE(gpu->model()->parameters()[0].is_cuda());
  const Outputs ref = RunAll(*cpu);
  const Outputs got = RunAll(*gpu);
  ExpectClose(got, ref, 1e-4, "cuda fp32 vs cpu fp32");
  EXPECT_EQ(RunAll(*gpu).plain, got.plain) << "CUDA fp32 not deterministic for a fixed seed";
}

TEST_F(CudaTest, Bf16CloseToCpuFp32) {
  auto cpu = TinyPolicy({torch::kCPU, torch::kFloat});
  auto gpu = TinyPolicy({torch::kCUDA, torch::kBFloat16});
  ExpectClose(RunAll(*gpu), RunAll(*cpu), 2e-2, "cuda bf16 vs cpu fp32");
}

}  // namespace
}  // namespace foresight::pi05
