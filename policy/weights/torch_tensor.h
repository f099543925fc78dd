// safetensors <-> torch::Tensor conversion.
#ifndef FORESIGHT_POLICY_WEIGHTS_TORCH_TENSOR_H_
#define FORESIGHT_POLICY_WEIGHTS_TORCH_TENSOR_H_

#include <ATen/core/Tensor.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "policy/weights/safetensors_writer.h"
#include "policy/weights/tensor_map.h"

namespace foresight::weights {

c10::ScalarType ToScalarType(DType dtype);
// Throws foresight::Error for torch dtypes safetensors cannot hold here (complex, qint, ...).
DType FromScalarType(c10::ScalarType type);

// An owning CPU tensor with the file's dtype and shape.
at::Tensor ReadTensor(const TensorRef& ref);
// Copies the tensor into `dest` (any device), converting to dest's dtype; the shapes must be
// equal. Only one tensor's worth of temporary memory is used, and only when the file's bytes
// are misaligned for their dtype. Throws naming the file and tensor (shape mismatch, BOOL bytes
// other than 0/1).
void CopyTensorInto(const TensorRef& ref, at::Tensor& dest);

// A writer source that copies `tensor` to CPU (cast to `cast` if given and the tensor is
// floating point) only when its turn to be written comes.
TensorSource TorchSource(std::string name, const at::Tensor& tensor,
                         std::optional<DType> cast = std::nullopt);

// Writes named tensors in order; see WriteSafetensors.
void WriteTorchSafetensors(const std::string& path,
                           const std::vector<std::pair<std::string, at::Tensor>>& tensors,
                           const std::map<std::string, std::string>& metadata = {},
                           std::optional<DType> cast = std::nullopt);

}  // namespace foresight::weights

#endif  // FORESIGHT_POLICY_WEIGHTS_TORCH_TENSOR_H_
