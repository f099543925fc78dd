// A name -> tensor view over one or more safetensors files (a sharded checkpoint), torch-free.
#ifndef FORESIGHT_POLICY_WEIGHTS_TENSOR_MAP_H_
#define FORESIGHT_POLICY_WEIGHTS_TENSOR_MAP_H_

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "policy/weights/safetensors_file.h"

namespace foresight::weights {

// A tensor inside one of the map's files.
struct TensorRef {
  const SafetensorsFile* file = nullptr;
  const TensorInfo* info = nullptr;
};

class TensorMap {
 public:
  // Opens a checkpoint: a .safetensors file, a HF shard index (*.safetensors.index.json, whose
  // "weight_map" names the shards) or a directory holding model.safetensors or
  // model.safetensors.index.json. Throws foresight::Error naming the file on any problem,
  // including a tensor present in two shards or missing from the shard the index names.
  static TensorMap Open(const std::string& path);
  // A map over already-opened files (tensor names must be unique across them).
  static TensorMap FromFiles(std::vector<SafetensorsFile> files);

  // Sorted names.
  std::vector<std::string> Names() const;
  size_t size() const { return refs_.size(); }
  bool Contains(const std::string& name) const { return refs_.count(name) > 0; }
  // nullptr file/info when absent.
  TensorRef Find(const std::string& name) const;
  // Metadata of all files merged (the first file wins on conflicting keys).
  const std::map<std::string, std::string>& metadata() const { return metadata_; }
  // "a.safetensors" or "a.safetensors (+2 shards)", for messages.
  std::string Describe() const;

 private:
  std::vector<std::unique_ptr<SafetensorsFile>> files_;
  std::map<std::string, TensorRef> refs_;
  std::map<std::string, std::string> metadata_;
};

}  // namespace foresight::weights

#endif  // FORESIGHT_POLICY_WEIGHTS_TENSOR_MAP_H_
