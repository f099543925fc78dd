// Element types of safetensors tensors (the format's dtype strings), torch-free.
#ifndef FORESIGHT_POLICY_WEIGHTS_DTYPE_H_
#define FORESIGHT_POLICY_WEIGHTS_DTYPE_H_

#include <cstddef>
#include <optional>
#include <string>

namespace foresight::weights {

// The dtypes foresight reads. F32, BF16 and F16 are also written; the others are read only.
enum class DType { kF64, kF32, kF16, kBF16, kI64, kI32, kI16, kI8, kU8, kBool };

// The safetensors spelling ("F32", "BF16", ...).
const char* DTypeName(DType dtype);

// Parses a safetensors dtype string; nullopt for dtypes foresight does not handle
// (F8_E4M3, U16, ...).
std::optional<DType> ParseDType(const std::string& name);

// Parses a user-facing dtype name: safetensors spelling or "float32"/"fp32"/"bf16"/... (any
// case). Throws foresight::Error listing the accepted names.
DType ParseDTypeFlag(const std::string& name);

// Bytes per element.
std::size_t DTypeSize(DType dtype);

}  // namespace foresight::weights

#endif  // FORESIGHT_POLICY_WEIGHTS_DTYPE_H_
