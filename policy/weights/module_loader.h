// Loading checkpoints into torch::nn::Module state (parameters and buffers) and saving them.
#ifndef FORESIGHT_POLICY_WEIGHTS_MODULE_LOADER_H_
#define FORESIGHT_POLICY_WEIGHTS_MODULE_LOADER_H_

#include <torch/nn/module.h>

#include <functional>
#include <map>
#include <optional>
#include <string>

#include "policy/weights/layout.h"
#include "policy/weights/load_options.h"
#include "policy/weights/tensor_map.h"

namespace foresight::weights {

// Maps every checkpoint key through `layout`, matches the result against
// module.named_parameters() and named_buffers(), and copies tensor by tensor (in file order,
// converting to each destination's dtype and device) into the module's own storage: peak
// memory is the module plus one tensor. Tied embeddings: a missing embed_tokens is taken from
// lm_head and vice versa; an lm_head the module lacks is ignored with a note (as is the unused
// gemma_expert.lm_head). Checks everything before copying anything: on missing (strict),
// unexpected (strict) or wrongly shaped tensors it throws foresight::Error listing all of them
// (truncated to options.max_listed per category) and leaves the module untouched.
LoadReport LoadIntoModule(torch::nn::Module& module, const TensorMap& checkpoint, Layout layout,
                          const LoadOptions& options = {});

// Opens `path` (see TensorMap::Open) and loads it with `layout`, or the detected layout.
LoadReport LoadCheckpoint(torch::nn::Module& module, const std::string& path,
                          std::optional<Layout> layout = std::nullopt,
                          const LoadOptions& options = {});

// Decides whether SaveModule writes a tensor; it sees the name and the value as it would be
// written (on the CPU, after the cast).
using SaveFilter = std::function<bool(const std::string& name, const at::Tensor& written)>;

// Writes the module's parameters and buffers under their own names (layout foresight), with
// `metadata` plus format=pt and foresight.layout=foresight. Floating tensors are cast to `cast`
// when given. With `keep`, only the tensors it accepts are written (delta checkpoints).
void SaveModule(const torch::nn::Module& module, const std::string& path,
                const std::map<std::string, std::string>& metadata = {},
                std::optional<DType> cast = std::nullopt, const SaveFilter& keep = nullptr);

}  // namespace foresight::weights

#endif  // FORESIGHT_POLICY_WEIGHTS_MODULE_LOADER_H_
