#include "core/yaml_fields.h"

#include <filesystem>

namespace foresight {

YAML::Node LoadYamlFile(const std::string& path) {
  FS_CHECK(std::filesystem::exists(path), path, ": file not found");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw Error(StrCat(path, ":", e.mark.line + 1, ": YAML syntax error: ", e.msg));
  } catch (const YAML::Exception& e) {
    throw Error(StrCat(path, ": cannot read YAML: ", e.what()));
  }
}

YamlFields::YamlFields(YAML::Node node, std::string file, std::string prefix)
    : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)) {}

YAML::Node YamlFields::Lookup(const std::string& key) const {
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return node_[key];
}

bool YamlFields::Has(const std::string& key) const {
  YAML::Node v = Lookup(key);
  return v.IsDefined() && !v.IsNull();
}

std::string YamlFields::Where(const std::string& key) const {
  YAML::Node v = Lookup(key);
  const int line = (v.IsDefined() ? v.Mark().line : node_.Mark().line) + 1;
  const std::string full = prefix_.empty() ? key : prefix_ + "." + key;
  return StrCat(file_, ":", line, ": field '", full, "'");
}

YamlFields YamlFields::Child(const std::string& key) const {
  YAML::Node v = Lookup(key);
  FS_CHECK(v.IsDefined() && v.IsMap(), Where(key), " must be a mapping");
  return YamlFields(v, file_, prefix_.empty() ? key : prefix_ + "." + key);
}

std::vector<YamlFields> YamlFields::Sequence(const std::string& key) const {
  YAML::Node v = Lookup(key);
  FS_CHECK(v.IsDefined() && v.IsSequence(), Where(key), " must be a list");
  std::vector<YamlFields> out;
  const std::string base = prefix_.empty() ? key : prefix_ + "." + key;
  for (size_t i = 0; i < v.size(); ++i) {
    out.emplace_back(v[i], file_, StrCat(base, "[", i, "]"));
  }
  return out;
}

void YamlFields::RejectUnknown(const std::set<std::string>& known) const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (known.count(k) == 0) {
      const std::string full = prefix_.empty() ? k : prefix_ + "." + k;
      throw Error(StrCat(file_, ":", kv.first.Mark().line + 1, ": unknown field '", full, "'"));
    }
  }
}

}  // namespace foresight
