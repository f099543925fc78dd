#include "policy/train/demo_source.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "core/fnv.h"
#include "core/paths.h"

namespace foresight::train {

std::string FingerprintEpisodes(const std::vector<DemoEpisode>& episodes) {
  Fnv1a64 f(kFnvTruncatedBasis);
  for (const auto& e : episodes) {
    f.Bytes(e.task.data(), e.task.size());
    f.Bytes(e.instruction.data(), e.instruction.size());
    const int n = e.length();
    f.Bytes(&n, sizeof(n));
    f.Bytes(e.actions.data(), e.actions.size() * sizeof(Action));
    f.Bytes(e.proprio.data(), e.proprio.size() * sizeof(Proprio));
    // Only when present, so that clean data keeps the fingerprint it had before the flag.
    if (!e.perturbed.empty()) f.Bytes(e.perturbed.data(), e.perturbed.size());
    // Every 8th frame's images: enough to tell datasets apart without hashing gigabytes.
    for (int t = 0; t < n; t += 8) {
      f.Bytes(e.agentview[t].pixels.data(), e.agentview[t].pixels.size());
      f.Bytes(e.wrist[t].pixels.data(), e.wrist[t].pixels.size());
    }
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(f.h));
  return buf;
}

InMemoryDemoSource::InMemoryDemoSource(std::vector<DemoEpisode> episodes)
    : episodes_(std::move(episodes)) {
  for (size_t i = 0; i < episodes_.size(); ++i) {
    const auto& e = episodes_[i];
    const size_t n = e.actions.size();
    FS_CHECK(n > 0, "demo episode ", i, " (", e.task, "): no frames");
    FS_CHECK(e.agentview.size() == n && e.wrist.size() == n && e.proprio.size() == n,
             "demo episode ", i, " (", e.task, "): ", n, " actions but ", e.agentview.size(),
             " agentview, ", e.wrist.size(), " wrist, ", e.proprio.size(), " proprio frames");
    FS_CHECK(e.perturbed.empty() || e.perturbed.size() == n, "demo episode ", i, " (", e.task,
             "): ", n, " actions but ", e.perturbed.size(), " perturbed flags");
  }
  fingerprint_ = FingerprintEpisodes(episodes_);
}

namespace {

std::vector<std::vector<int>> EpisodesByTask(const DemoSource& source) {
  std::map<std::string, std::vector<int>> by_task;
  std::vector<std::string> order;
  for (int i = 0; i < source.num_episodes(); ++i) {
    const std::string& task = source.episode(i).task;
    if (!by_task.count(task)) order.push_back(task);
    by_task[task].push_back(i);
  }
  std::vector<std::vector<int>> out;
  for (const auto& t : order) out.push_back(by_task[t]);
  return out;
}

}  // namespace

std::vector<int> TrainEpisodes(const DemoSource& source, int held_out_per_task) {
  std::vector<int> out;
  for (const auto& eps : EpisodesByTask(source)) {
    // A task with too few episodes keeps at least one for training.
    const int keep = std::max<int>(1, static_cast<int>(eps.size()) - held_out_per_task);
    out.insert(out.end(), eps.begin(), eps.begin() + keep);
  }
  return out;
}

std::vector<int> HeldOutEpisodes(const DemoSource& source, int held_out_per_task) {
  std::vector<int> out;
  for (const auto& eps : EpisodesByTask(source)) {
    const int keep = std::max<int>(1, static_cast<int>(eps.size()) - held_out_per_task);
    out.insert(out.end(), eps.begin() + keep, eps.end());
  }
  return out;
}

std::vector<std::string> FindDemoFiles(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  auto is_demo = [](const fs::path& p) {
    const std::string name = p.filename().string();
    return name.size() > 10 && name.compare(name.size() - 10, 10, "_demo.hdf5") == 0;
  };
  for (const auto& raw : paths) {
    const fs::path p = RepoPath(raw);
    FS_CHECK(fs::exists(p), "demo path '", p.string(), "' does not exist");
    if (fs::is_directory(p)) {
      for (const auto& entry : fs::recursive_directory_iterator(p)) {
        if (entry.is_regular_file() && is_demo(entry.path()))
          files.push_back(entry.path().string());
      }
    } else {
      files.push_back(p.string());
    }
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

}  // namespace foresight::train
