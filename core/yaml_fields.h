// Typed access to YAML fields with errors that name the file, line, field and value.
//
// Every config loader in foresight (tasks, model configs, sweeps, devices) reads through
// YamlFields so a user who mistypes a value is told exactly where.
#ifndef FORESIGHT_CORE_YAML_FIELDS_H_
#define FORESIGHT_CORE_YAML_FIELDS_H_

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"

namespace foresight {

// Loads a YAML file; throws Error("<file>: ...") if it is missing or malformed.
YAML::Node LoadYamlFile(const std::string& path);

// A YAML mapping together with the file it came from, for error messages.
class YamlFields {
 public:
  YamlFields(YAML::Node node, std::string file, std::string prefix = "");

  // Required field; throws if missing or not convertible to T.
  template <typename T>
  T Get(const std::string& key) const;
  // Optional field with a default.
  template <typename T>
  T Get(const std::string& key, const T& fallback) const;
  bool Has(const std::string& key) const;
  // Child mapping (required).
  YamlFields Child(const std::string& key) const;
  // Elements of a required sequence field, each wrapped for error reporting.
  std::vector<YamlFields> Sequence(const std::string& key) const;
  // Throws if the mapping holds a key not in `known` (catches typos in config files).
  void RejectUnknown(const std::set<std::string>& known) const;

  // "<file>:<line>: field '<prefix.key>'" for messages about a field.
  std::string Where(const std::string& key) const;
  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }

 private:
  YAML::Node Lookup(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
};

template <typename T>
T YamlFields::Get(const std::string& key) const {
  YAML::Node v = Lookup(key);
  FS_CHECK(v.IsDefined() && !v.IsNull(), Where(key), " is required but missing");
  try {
    return v.as<T>();
  } catch (const YAML::Exception&) {
    std::string text = v.IsScalar() ? v.Scalar() : std::string("<non-scalar>");
    throw Error(StrCat(Where(key), ": cannot read value '", text, "' as the expected type"));
  }
}

template <typename T>
T YamlFields::Get(const std::string& key, const T& fallback) const {
  if (!Has(key)) return fallback;
  return Get<T>(key);
}

}  // namespace foresight

#endif  // FORESIGHT_CORE_YAML_FIELDS_H_
