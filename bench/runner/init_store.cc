#include "bench/runner/init_store.h"

#include <filesystem>

#include "core/error.h"
#include "sim/tasks/init_generation.h"

namespace foresight {

struct InitStateStore::PerTask {
  std::mutex mu;
  bool loaded = false;
  bool stored = false;
  std::vector<sim::InitState> states;                  // stored file, or generated prefix
  std::map<int, sim::InitState> generated;             // generated on demand
  std::unique_ptr<sim::InitStateGenerator> generator;  // when not stored
};

InitStateStore::PerTask& InitStateStore::Entry(const sim::TaskSpec& task) {
  std::shared_ptr<PerTask> e;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto& slot = tasks_[task.id];
    if (!slot) slot = std::make_shared<PerTask>();
    e = slot;
  }
  std::lock_guard<std::mutex> lock(e->mu);
  if (!e->loaded) {
    if (std::filesystem::exists(sim::InitStatePath(task))) {
      e->states = sim::LoadEvalInitStates(task);
      e->stored = true;
    }
    e->loaded = true;
  }
  return *e;
}

bool InitStateStore::Stored(const sim::TaskSpec& task) { return Entry(task).stored; }

sim::InitState InitStateStore::Get(const sim::TaskSpec& task, int index) {
  FS_CHECK(index >= 0, task.id, ": init state index must be >= 0, got ", index);
  PerTask& e = Entry(task);
  std::lock_guard<std::mutex> lock(e.mu);
  if (e.stored) {
    FS_CHECK(index < static_cast<int>(e.states.size()), task.id, ": init state ", index,
             " out of range (", e.states.size(), " stored in ", sim::InitStatePath(task), ")");
    return e.states[static_cast<size_t>(index)];
  }
  auto it = e.generated.find(index);
  if (it != e.generated.end()) return it->second;
  if (!e.generator) e.generator = std::make_unique<sim::InitStateGenerator>(task);
  sim::InitState s = e.generator->Generate(sim::SeedStream::kEval, index);
  // the stored files hold rounded values; round the same way so both sources agree
  for (double& q : s.qpos) q = sim::RoundForStorage(q);
  for (auto& f : s.fixtures) {
    for (double& p : f.pos_m) p = sim::RoundForStorage(p);
    f.yaw_rad = sim::RoundForStorage(f.yaw_rad);
  }
  e.generated.emplace(index, s);
  return s;
}

InitStateStore& SharedInitStateStore() {
  static InitStateStore store;
  return store;
}

}  // namespace foresight
