// The input processing a trained checkpoint was trained with, as pi05::InputProcessing
// (torch-free): resize-with-pad cameras, the configured tokenizer with the plain prompt, and
// openpi quantile normalisation with the checkpoint's norm stats.
#ifndef FORESIGHT_POLICY_TRAIN_TRAINED_PROCESSING_H_
#define FORESIGHT_POLICY_TRAIN_TRAINED_PROCESSING_H_

#include <memory>
#include <string>

#include "policy/pi05/input_processing.h"
#include "policy/preprocess/norm_stats.h"
#include "policy/text/tokenizer_config.h"

namespace foresight::train {

// Throws when `stats` lacks "state" or "actions" or the tokenizer cannot be loaded.
pi05::InputProcessing MakeTrainedInputProcessing(const preprocess::NormStatsSet& stats,
                                                 const text::TokenizerConfig& tokenizer);

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_TRAINED_PROCESSING_H_
