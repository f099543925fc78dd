// A read-only, memory-mapped safetensors file (torch-free).
//
// Format: an 8-byte little-endian header length N, N bytes of JSON
// {name: {"dtype", "shape", "data_offsets": [begin, end]}, "__metadata__": {str: str}}, then the
// raw little-endian tensor bytes; offsets are relative to the first byte after the header.
// Open() validates everything up front (sizes, offsets, overlaps, dtypes), so later reads never
// see garbage. The file is mapped, not read: a 7 GB checkpoint costs address space, and
// Release() drops a tensor's pages once it has been copied into its destination.
#ifndef FORESIGHT_POLICY_WEIGHTS_SAFETENSORS_FILE_H_
#define FORESIGHT_POLICY_WEIGHTS_SAFETENSORS_FILE_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "policy/weights/dtype.h"

namespace foresight::weights {

// Largest JSON header accepted, in bytes (the reference implementation's limit).
inline constexpr std::uint64_t kMaxHeaderBytes = 100u << 20;

// One tensor's header entry.
struct TensorInfo {
  std::string name;
  DType dtype = DType::kF32;
  std::vector<std::int64_t> shape;
  std::uint64_t begin = 0;  // byte offset into the data section
  std::uint64_t end = 0;    // one past the last byte

  std::int64_t numel() const;
  std::uint64_t nbytes() const { return end - begin; }
};

// "[2, 3]".
std::string ShapeString(const std::vector<std::int64_t>& shape);

class SafetensorsFile {
 public:
  // Maps and validates `path`. Throws foresight::Error naming the file, the tensor and the
  // problem (truncated file, header length beyond the file, bad JSON, unknown dtype, offsets
  // out of range, overlapping or not matching dtype x shape, duplicate names).
  static SafetensorsFile Open(const std::string& path);

  SafetensorsFile(SafetensorsFile&& other) noexcept;
  SafetensorsFile& operator=(SafetensorsFile&& other) noexcept;
  SafetensorsFile(const SafetensorsFile&) = delete;
  SafetensorsFile& operator=(const SafetensorsFile&) = delete;
  ~SafetensorsFile();

  const std::string& path() const { return path_; }
  std::uint64_t file_bytes() const { return file_bytes_; }
  std::uint64_t header_bytes() const { return header_bytes_; }

  // Every tensor, sorted by name.
  const std::vector<TensorInfo>& tensors() const { return tensors_; }
  // nullptr when absent.
  const TensorInfo* Find(const std::string& name) const;
  // Throws naming the file when absent.
  const TensorInfo& Get(const std::string& name) const;
  // The "__metadata__" map (empty when the file has none).
  const std::map<std::string, std::string>& metadata() const { return metadata_; }

  // The tensor's bytes inside the mapping (valid while this object lives). May be unaligned.
  const std::uint8_t* Data(const TensorInfo& info) const;
  // Tells the kernel the tensor's pages are no longer needed (they are re-read on next use).
  void Release(const TensorInfo& info) const;

 private:
  SafetensorsFile() = default;
  void Unmap();

  std::string path_;
  std::uint64_t file_bytes_ = 0;
  std::uint64_t header_bytes_ = 0;
  const std::uint8_t* map_ = nullptr;
  std::vector<TensorInfo> tensors_;
  std::map<std::string, std::string> metadata_;
};

}  // namespace foresight::weights

#endif  // FORESIGHT_POLICY_WEIGHTS_SAFETENSORS_FILE_H_
