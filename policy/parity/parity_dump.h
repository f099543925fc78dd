// Writes what policy/parity/parity.py needs to compare our SigLIP and Gemma against Hugging Face
// transformers: random weights (our names), inputs and our outputs, in one safetensors file.
#ifndef FORESIGHT_POLICY_PARITY_PARITY_DUMP_H_
#define FORESIGHT_POLICY_PARITY_PARITY_DUMP_H_

#include <torch/torch.h>

#include <map>
#include <string>

#include "policy/pi05/config.h"

namespace foresight::parity {

// Minimal safetensors writer (F32, F64, I64 only; CPU tensors, made contiguous). Metadata
// strings go into "__metadata__". Throws foresight::Error on I/O failure.
void WriteSafetensors(const std::string& path, const std::map<std::string, torch::Tensor>& tensors,
                      const std::map<std::string, std::string>& metadata);

// Builds the model of `cfg` with random weights (seed), runs
//   vision: vision_tower(pixels) for 2 random images -> "output.vision" [2, P, Wv]
//   gemma:  language_model on `max_token_len` random ids, causal mask (all ar flags 1),
//           positions 0..T-1, after the final norm -> "output.gemma" [1, T, W]
// and writes weights ("vision_tower.*", "language_model.*"), inputs ("input.pixels",
// "input.ids") and outputs, with the config in the metadata.
void DumpParity(const pi05::Pi05Config& cfg, std::uint64_t seed, const std::string& path);

}  // namespace foresight::parity

#endif  // FORESIGHT_POLICY_PARITY_PARITY_DUMP_H_
