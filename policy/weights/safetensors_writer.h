// Writes safetensors files one tensor at a time (torch-free).
#ifndef FORESIGHT_POLICY_WEIGHTS_SAFETENSORS_WRITER_H_
#define FORESIGHT_POLICY_WEIGHTS_SAFETENSORS_WRITER_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "policy/weights/dtype.h"

namespace foresight::weights {

// Receives a tensor's little-endian bytes, possibly in several pieces.
using ByteSink = std::function<void(const void* data, std::size_t bytes)>;

// One tensor to write. `write_bytes` is called once, when the tensor's turn comes, and must
// push exactly numel x DTypeSize(dtype) bytes into the sink; producing bytes lazily lets a
// caller convert or copy one tensor at a time instead of holding a second copy of the model.
struct TensorSource {
  std::string name;
  DType dtype = DType::kF32;
  std::vector<std::int64_t> shape;
  std::function<void(const ByteSink& sink)> write_bytes;
};

// A TensorSource over bytes that outlive the write.
TensorSource BufferSource(std::string name, DType dtype, std::vector<std::int64_t> shape,
                          const void* data);

// Writes `tensors` (in the given order) and `metadata` to `path`, via a temporary file renamed
// into place, so a failed write never leaves a half-written checkpoint under `path`. The JSON
// header is space-padded to a multiple of 8 bytes, as the reference writer does. Throws
// foresight::Error naming the file (and tensor) on duplicate or empty names, a producer that
// pushes the wrong byte count, or an IO error.
void WriteSafetensors(const std::string& path, const std::vector<TensorSource>& tensors,
                      const std::map<std::string, std::string>& metadata = {});

}  // namespace foresight::weights

#endif  // FORESIGHT_POLICY_WEIGHTS_SAFETENSORS_WRITER_H_
