#include "policy/weights/tensor_map.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "core/strings.h"

namespace foresight::weights {
namespace {

namespace fs = std::filesystem;

// Returns shard path -> tensor names the index assigns to it.
std::map<std::string, std::set<std::string>> ReadIndex(const std::string& path) {
  std::ifstream in(path);
  FS_CHECK(in.good(), path, ": cannot open");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw Error(StrCat(path, ": not valid JSON: ", e.what()));
  }
  FS_CHECK(j.is_object() && j.contains("weight_map") && j["weight_map"].is_object(), path,
           ": field 'weight_map' (an object tensor -> shard file) is missing");
  const fs::path dir = fs::path(path).parent_path();
  std::map<std::string, std::set<std::string>> shards;
  for (auto it = j["weight_map"].begin(); it != j["weight_map"].end(); ++it) {
    FS_CHECK(it->is_string(), path, ": weight_map['", it.key(), "'] must be a file name");
    const std::string shard = it->get<std::string>();
    FS_CHECK(shard.find("..") == std::string::npos && !fs::path(shard).is_absolute(), path,
             ": weight_map['", it.key(), "'] = '", shard, "' must name a file next to the index");
    shards[(dir / shard).string()].insert(it.key());
  }
  FS_CHECK(!shards.empty(), path, ": weight_map is empty");
  return shards;
}

}  // namespace

TensorMap TensorMap::FromFiles(std::vector<SafetensorsFile> files) {
  TensorMap map;
  for (SafetensorsFile& f : files)
    map.files_.push_back(std::make_unique<SafetensorsFile>(std::move(f)));
  for (const auto& f : map.files_) {
    for (const TensorInfo& t : f->tensors()) {
      auto [it, inserted] = map.refs_.emplace(t.name, TensorRef{f.get(), &t});
      FS_CHECK(inserted, f->path(), ": tensor '", t.name, "' is also in ", it->second.file->path());
    }
    for (const auto& [k, v] : f->metadata()) map.metadata_.emplace(k, v);
  }
  return map;
}

TensorMap TensorMap::Open(const std::string& path) {
  std::string p = path;
  if (fs::is_directory(p)) {
    if (fs::exists(fs::path(p) / "model.safetensors")) {
      p = (fs::path(p) / "model.safetensors").string();
    } else if (fs::exists(fs::path(p) / "model.safetensors.index.json")) {
      p = (fs::path(p) / "model.safetensors.index.json").string();
    } else {
      throw Error(StrCat(path,
                         ": directory holds neither model.safetensors nor "
                         "model.safetensors.index.json"));
    }
  }
  if (!EndsWith(p, ".index.json")) {
    std::vector<SafetensorsFile> one;
    one.push_back(SafetensorsFile::Open(p));
    return FromFiles(std::move(one));
  }
  const auto shards = ReadIndex(p);
  std::vector<SafetensorsFile> files;
  for (const auto& [shard, names] : shards) {
    files.push_back(SafetensorsFile::Open(shard));
    for (const std::string& n : names) {
      FS_CHECK(files.back().Find(n) != nullptr, p, ": the index places '", n, "' in ", shard,
               ", which does not hold it");
    }
  }
  return FromFiles(std::move(files));
}

std::vector<std::string> TensorMap::Names() const {
  std::vector<std::string> names;
  names.reserve(refs_.size());
  for (const auto& [n, r] : refs_) names.push_back(n);
  return names;
}

TensorRef TensorMap::Find(const std::string& name) const {
  auto it = refs_.find(name);
  return it == refs_.end() ? TensorRef{} : it->second;
}

std::string TensorMap::Describe() const {
  if (files_.empty()) return "(empty checkpoint)";
  std::string d = files_.front()->path();
  if (files_.size() > 1) d += StrCat(" (+", files_.size() - 1, " shards)");
  return d;
}

}  // namespace foresight::weights
