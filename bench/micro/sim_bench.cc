// Simulator micro-benchmarks: physics per control step, camera renders, a full observed step,
// and parallel environments. Results: results/perf/sim.md.
//
//   source scripts/env.sh && build/bench/micro/sim_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "sim/demo_rollout.h"
#include "sim/env.h"
#include "sim/renderer.h"
#include "sim/scene_xml.h"

namespace foresight::sim {
namespace {

// The demo scene (tabletop, one cube) plus five resting boxes: nv 45 and ~20-40 contacts, like
// a LIBERO-Spatial table (6 movable objects).
std::shared_ptr<const Model> MakeBenchModel(const std::string& integrator) {
  {
    std::vector<XmlFragment> frags = {DemoCubeFragment(-0.16, 0.0, 0.90)};
    for (int i = 0; i < 5; ++i) {
      XmlFragment f;
      f.worldbody = "<body name=\"box" + std::to_string(i) + "\" pos=\"" +
                    std::to_string(0.05 + 0.06 * i) +
                    " 0.2 0.9\"><freejoint/>"
                    "<geom type=\"box\" size=\"0.025 0.025 0.03\" pos=\"0 0 0.03\"/></body>";
      frags.push_back(f);
    }
    SceneXmlOptions o;
    o.integrator = integrator;
    return Model::FromXmlString(ComposeSceneXml(o, frags), "bench scene");
  }
}

std::shared_ptr<const Model> BenchModel() {
  static std::shared_ptr<const Model> model = MakeBenchModel("implicit");
  return model;
}

// A smooth arm motion with periodic gripper toggles, so contacts and the OSC are exercised.
Action Wiggle(int t) {
  const double s = std::sin(0.15 * t), c = std::cos(0.11 * t);
  return {0.5 * s, 0.5 * c, 0.3 * std::sin(0.07 * t), 0.2 * c,
          0.0,     0.2 * s, (t / 20) % 2 ? 1.0 : -1.0};
}

EnvOptions Sized(int px) {
  EnvOptions o;
  o.image_width = o.image_height = px;
  return o;
}

// arg: 0 implicit (default scene), 1 Euler
void BM_PhysicsControlStep(benchmark::State& state) {
  static std::shared_ptr<const Model> euler = MakeBenchModel("Euler");
  Env env(state.range(0) == 0 ? BenchModel() : euler);
  const SimState start = env.GetState();
  int t = 0;
  for (auto _ : state) {
    if (!env.Step(Wiggle(t++)).ok || t == 400) {
      env.Reset(start);
      t = 0;
    }
  }
  state.SetLabel(state.range(0) == 0 ? "implicit" : "Euler");
}
BENCHMARK(BM_PhysicsControlStep)->ArgName("euler")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Reference: 25 bare mj_step calls holding the start pose with constant gravity-compensating
// torques (no OSC), to separate MuJoCo's cost from the controller's.
void BM_Mujoco25Steps(benchmark::State& state) {
  auto model = BenchModel();
  const mjModel* m = model->raw();
  Env env(model);
  mjData* d = mj_makeData(m);
  mj_copyData(d, m, env.data());
  for (auto _ : state) {
    for (int k = 0; k < 25; ++k) mj_step(m, d);
  }
  mj_deleteData(d);
}
BENCHMARK(BM_Mujoco25Steps)->Unit(benchmark::kMillisecond);

// args: image size, camera (0 agentview, 1 wrist), MSAA samples, FBO (1) or window buffer (0)
void BM_Render(benchmark::State& state) {
  auto model = BenchModel();
  Env env(model);
  RenderOptions ro;
  ro.width = ro.height = static_cast<int>(state.range(0));
  ro.offscreen_samples = static_cast<int>(state.range(2));
  ro.offscreen_fbo = state.range(3) != 0;
  Renderer renderer(*model, ro);
  const int cam =
      state.range(1) == 0 ? model->robot().agentview_camera : model->robot().eye_in_hand_camera;
  ImageU8 image;
  for (auto _ : state) {
    renderer.Render(env.data(), cam, &image);
    benchmark::DoNotOptimize(image.pixels.data());
  }
}
BENCHMARK(BM_Render)
    ->ArgNames({"px", "cam", "msaa", "fbo"})
    ->Args({128, 0, 0, 1})
    ->Args({128, 1, 0, 1})
    ->Args({224, 0, 0, 1})
    ->Args({224, 1, 0, 1})
    ->Args({224, 0, 4, 1})
    ->Args({224, 0, 0, 0})
    ->Unit(benchmark::kMillisecond);

// One policy-facing control step: physics + OSC, then both cameras rendered.
void BM_FullStepWithRenders(benchmark::State& state) {
  const int px = static_cast<int>(state.range(0));
  Env env(BenchModel(), Sized(px));
  const SimState start = env.GetState();
  (void)env.Observe(true);  // creates the GL context outside the timing
  int t = 0;
  for (auto _ : state) {
    if (!env.Step(Wiggle(t++)).ok || t == 400) {
      env.Reset(start);
      t = 0;
    }
    const Observation obs = env.Observe(true);
    benchmark::DoNotOptimize(obs.agentview.pixels.data());
  }
}
BENCHMARK(BM_FullStepWithRenders)->Arg(128)->Arg(224)->Unit(benchmark::kMillisecond);

// Independent environments on worker threads, each with its own mjData and OSMesa context.
// items/s is the aggregate control-step rate; compare threads:2 with threads:1.
void BM_ParallelEnvs(benchmark::State& state) {
  Env env(BenchModel(), Sized(224));
  const SimState start = env.GetState();
  (void)env.Observe(true);
  int t = 0;
  for (auto _ : state) {
    if (!env.Step(Wiggle(t++)).ok || t == 400) {
      env.Reset(start);
      t = 0;
    }
    const Observation obs = env.Observe(true);
    benchmark::DoNotOptimize(obs.agentview.pixels.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParallelEnvs)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foresight::sim

BENCHMARK_MAIN();
