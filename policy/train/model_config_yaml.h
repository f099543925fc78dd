// Pi05Config -> YAML (every field, resolved) in configs/model's layout (torch-free).
//
// Stored in each exported checkpoint so a loader can tell exactly which architecture made it
// and refuse a checkpoint of another config with the differing fields named.
#ifndef FORESIGHT_POLICY_TRAIN_MODEL_CONFIG_YAML_H_
#define FORESIGHT_POLICY_TRAIN_MODEL_CONFIG_YAML_H_

#include <string>
#include <vector>

#include "policy/pi05/config.h"

namespace foresight::train {

std::string ModelConfigToYaml(const pi05::Pi05Config& cfg);

// "section.field: a != b" for every field whose value differs (both given as ModelConfigToYaml
// text); empty when equal.
std::vector<std::string> DiffConfigYaml(const std::string& a, const std::string& b);

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_MODEL_CONFIG_YAML_H_
