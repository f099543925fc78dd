#include "bench/runner/device_profile.h"

#include "core/error.h"
#include "core/yaml_fields.h"

namespace foresight {

DeviceProfile LoadDeviceProfile(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  FS_CHECK(root.IsMap(), path, ": a device profile must be a mapping");
  const YamlFields f(root, path);
  f.RejectUnknown({"device", "description", "source", "hardware", "paths"});
  DeviceProfile p;
  p.file = path;
  p.device = f.Get<std::string>("device");
  p.description = f.Get<std::string>("description", "");
  const YamlFields paths = f.Child("paths");
  for (const auto& kv : paths.node()) {
    const std::string name = kv.first.as<std::string>();
    const YamlFields e = paths.Child(name);
    e.RejectUnknown({"vit_ms", "llm_ms", "expert_ms", "total_ms"});
    DevicePath d;
    d.vit_ms = e.Get<double>("vit_ms");
    d.llm_ms = e.Get<double>("llm_ms");
    d.expert_ms = e.Get<double>("expert_ms");
    d.total_ms = e.Get<double>("total_ms", d.vit_ms + d.llm_ms + d.expert_ms);
    for (const auto& [k, v] : {std::pair<const char*, double>{"vit_ms", d.vit_ms},
                               {"llm_ms", d.llm_ms},
                               {"expert_ms", d.expert_ms},
                               {"total_ms", d.total_ms}}) {
      FS_CHECK(v >= 0, e.Where(k), ": must be >= 0 ms, got ", v);
    }
    FS_CHECK(d.total_ms + 1.0 >= d.vit_ms + d.llm_ms + d.expert_ms, e.Where("total_ms"), ": ",
             d.total_ms,
             " ms is less than vit + llm + expert = ", d.vit_ms + d.llm_ms + d.expert_ms, " ms");
    p.paths[name] = d;
  }
  FS_CHECK(!p.paths.empty(), f.Where("paths"), ": no execution paths");
  return p;
}

LatencyProfile PathLatency(const DeviceProfile& profile, const std::string& path,
                           double correction_ms) {
  auto it = profile.paths.find(path);
  if (it == profile.paths.end()) {
    std::string known;
    for (const auto& kv : profile.paths) known += (known.empty() ? "" : ", ") + kv.first;
    throw Error(StrCat(profile.file, ": no execution path '", path, "' (known: ", known, ")"));
  }
  FS_CHECK(correction_ms >= 0, "correction_ms must be >= 0, got ", correction_ms);
  const DevicePath& d = it->second;
  // total_ms may include overheads beyond the three parts: charge them to the VLM call so the
  // full request takes total_ms.
  const double vlm_ms = d.total_ms - d.expert_ms;
  return LatencyProfile{vlm_ms, d.expert_ms, correction_ms};
}

LatencyModel DeviceLatency(const DeviceProfile& profile, const std::string& path, double control_hz,
                           double correction_ms) {
  return LatencyFromProfile(PathLatency(profile, path, correction_ms), control_hz);
}

}  // namespace foresight
