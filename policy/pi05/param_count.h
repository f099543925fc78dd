// Parameter counts of a pi0.5 config, per component, computed from the config alone (no
// allocation: the full model is 3.35 B parameters). tests/policy_model checks them against the
// built modules' named_parameters().
#ifndef FORESIGHT_POLICY_PI05_PARAM_COUNT_H_
#define FORESIGHT_POLICY_PI05_PARAM_COUNT_H_

#include <cstdint>

#include "policy/pi05/config.h"

namespace foresight::pi05 {

struct ParameterCounts {
  std::int64_t vision = 0;       // SigLIP ViT (patch + position embeddings, blocks, final LN)
  std::int64_t projector = 0;    // multi_modal_projector
  std::int64_t vlm = 0;          // Gemma VLM incl. the token embedding
  std::int64_t vlm_embedding = 0;  // of which the token embedding
  std::int64_t expert = 0;       // action expert incl. adaRMS dense layers
  std::int64_t projections = 0;  // action_in/out_proj, time_mlp_in/out (+ state MLP)
  std::int64_t correction = 0;   // future correction module (0 when disabled)
  std::int64_t pi05_total() const { return vision + projector + vlm + expert + projections; }
};

ParameterCounts CountParameters(const Pi05Config& cfg);

// Parameters of the correction module alone.
std::int64_t CountCorrectionParameters(const CorrectionConfig& c, int vlm_dim, int token_dim,
                                       int action_dim, int proprio_dim);

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_PARAM_COUNT_H_
