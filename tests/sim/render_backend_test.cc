// Render backends: EGL and OSMesa draw the same scene alike, a process keeps one GL provider,
// and bad names are rejected. Each backend's image comes from a child process (this binary
// with a disabled test enabled), because a process holds one GL provider for its lifetime.
#include "sim/render_backend.h"

#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim/env.h"
#include "sim_test_util.h"

extern char** environ;

namespace foresight::sim {
namespace {

constexpr int kSize = 96;

// Child side: renders the agentview of the tabletop scene with the backend FORESIGHT_GL names
// and writes its RGB bytes to FORESIGHT_RENDER_DUMP.
class RenderBackendChild : public testing::SimTest {};

TEST_F(RenderBackendChild, DISABLED_DumpAgentview) {
  const char* out = std::getenv("FORESIGHT_RENDER_DUMP");
  ASSERT_NE(out, nullptr);
  Env env(Scene(), testing::Sized(kSize));
  const Observation obs = env.Observe(true);
  std::ofstream f(out, std::ios::binary);
  f.write(reinterpret_cast<const char*>(obs.agentview.pixels.data()),
          static_cast<std::streamsize>(obs.agentview.pixels.size()));
  ASSERT_TRUE(f.good());
}

// Runs DumpAgentview in a child with FORESIGHT_GL=backend; returns its pixels (empty on failure).
std::vector<unsigned char> RenderInChild(const std::string& backend) {
  const std::string dump = ::testing::TempDir() + "render_" + backend + ".rgb";
  std::remove(dump.c_str());
  std::vector<std::string> env_strings = {"FORESIGHT_GL=" + backend,
                                          "FORESIGHT_RENDER_DUMP=" + dump};
  for (char** e = environ; *e; ++e) {
    const std::string s = *e;
    if (s.rfind("FORESIGHT_GL=", 0) != 0 && s.rfind("FORESIGHT_RENDER_DUMP=", 0) != 0) {
      env_strings.push_back(s);
    }
  }
  std::vector<char*> envp;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::string exe = "/proc/self/exe", all = "--gtest_also_run_disabled_tests",
              filter = "--gtest_filter=RenderBackendChild.DISABLED_DumpAgentview";
  char* argv[] = {exe.data(), all.data(), filter.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv, envp.data()) != 0) return {};
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return {};
  std::ifstream f(dump, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(RenderBackend, EglDrawsWhatOsMesaDraws) {
  const std::vector<unsigned char> osmesa = RenderInChild("osmesa");
  const std::vector<unsigned char> egl = RenderInChild("egl");
  ASSERT_EQ(osmesa.size(), size_t(kSize * kSize * 3)) << "the OSMesa child failed";
  ASSERT_EQ(egl.size(), osmesa.size()) << "the EGL child failed (libEGL.so.1 and a vendor: "
                                          "libegl1 + libegl-mesa0, or NVIDIA's driver)";
  double diff = 0, mean = 0, mean2 = 0;
  for (size_t i = 0; i < egl.size(); ++i) {
    diff += std::abs(int(egl[i]) - int(osmesa[i]));
    mean += egl[i];
    mean2 += double(egl[i]) * egl[i];
  }
  const double n = static_cast<double>(egl.size());
  diff /= n;
  const double sd = std::sqrt(std::max(0.0, mean2 / n - (mean / n) * (mean / n)));
  EXPECT_GT(sd, 10.0) << "EGL image is blank";
  // Same scene, same camera: on llvmpipe the two are the same rasteriser; a GPU may differ in
  // rounding and edge coverage, not in content.
  EXPECT_LT(diff, 3.0) << "mean |EGL - OSMesa| per channel";
}

TEST(RenderBackend, OneGlProviderPerProcess) {
  // This process renders with OSMesa (the default); an EGL context in it must be refused,
  // not mixed: MuJoCo binds its GL functions process-wide.
  auto osmesa = CreateRenderBackend(RenderBackendKind::kOsMesa, 8, 8);
  try {
    CreateRenderBackend(RenderBackendKind::kEgl, 8, 8);
    FAIL() << "an EGL backend was created in an OSMesa process";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("already renders with 'osmesa'"), std::string::npos)
        << e.what();
  }
}

TEST(RenderBackend, NamesParseAndBadOnesAreRejected) {
  EXPECT_EQ(ParseRenderBackend("egl", "x"), RenderBackendKind::kEgl);
  EXPECT_EQ(ParseRenderBackend("osmesa", "x"), RenderBackendKind::kOsMesa);
  EXPECT_EQ(RenderBackendName(RenderBackendKind::kEgl), "egl");
  try {
    ParseRenderBackend("glx", "environment variable FORESIGHT_GL");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("FORESIGHT_GL: unknown render backend 'glx'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace foresight::sim
