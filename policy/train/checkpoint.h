// Exported (inference) checkpoints of trained models.
//
// A checkpoint is a directory:
//   model.safetensors       the π0.5 weights (the EMA weights of the run that made them)
//   correction.safetensors  the future correction module (correction stages only)
//   norm_stats.json         state/action statistics (openpi layout) the model was trained with
//   model_config.yaml, train_config.yaml   the resolved configs (also in the metadata)
// model.safetensors' __metadata__ holds foresight.model_config (YAML), foresight.train_config
// (YAML), foresight.norm_stats (JSON), foresight.tokenizer_config (path), foresight.data_hash,
// foresight.steps, foresight.mode, foresight.git_revision and foresight.command.
//
// A delta checkpoint (exported with a base) stores in model.safetensors only the tensors whose
// exported bytes differ from the base's, e.g. the correction stages' action expert while the
// frozen ViT and VLM stay in the BC checkpoint; it keeps every checkpoint of the three shipped
// policies under 16 MB. base.txt names the base directory relative to the checkpoint, and the
// metadata holds the FNV-1a hash of the base's model.safetensors (foresight.base_model_fnv), so
// a moved or retrained base fails loudly instead of mixing weights.
#ifndef FORESIGHT_POLICY_TRAIN_CHECKPOINT_H_
#define FORESIGHT_POLICY_TRAIN_CHECKPOINT_H_

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "policy/correction/correction.h"
#include "policy/pi05/pi05_model.h"
#include "policy/pi05/pi05_policy.h"
#include "policy/preprocess/norm_stats.h"
#include "policy/weights/dtype.h"

namespace foresight::train {

struct CheckpointInfo {
  std::string dir;
  std::map<std::string, std::string> metadata;  // model.safetensors' __metadata__
  pi05::Pi05Config model_config;                // parsed from foresight.model_config
  preprocess::NormStatsSet norm_stats;
  std::string tokenizer_config;  // path (repo-relative)
  bool has_correction = false;
};

// Writes the directory (files replaced atomically one by one). `correction` may be null.
void ExportCheckpoint(const std::string& dir, pi05::Pi05ModelImpl& model,
                      correction::FutureCorrectionImpl* correction, const pi05::Pi05Config& cfg,
                      const preprocess::NormStatsSet& stats,
                      std::map<std::string, std::string> metadata, weights::DType dtype,
                      const std::string& base_dir = "");

// FNV-1a 64 of a file's bytes, as 16 hex digits.
std::string FileFnv64(const std::string& path);

// Reads the metadata and norm stats; throws foresight::Error naming the file on problems.
CheckpointInfo ReadCheckpointInfo(const std::string& dir);

// Throws foresight::Error listing the differing fields when the checkpoint was made with a
// model config other than `expected`. Fields a checkpoint leaves out take their defaults.
// model_weights_only: compare only what shapes model.safetensors, leaving out the options of
// the correction head (correction.residual_mean), which live in correction.safetensors; a
// delta's base is checked so.
void CheckSameConfig(const CheckpointInfo& info, const pi05::Pi05Config& expected,
                     bool model_weights_only = false);

// Loads the weights into `model` (and `correction` when given and present); checks the config.
// new_state_mlp: `model` has a state MLP (state_mlp_in/out) that the checkpoint, made without
// state conditioning (`expected` says so), lacks; it keeps its init (train config
// correction.future_state on a base without one). A delta checkpoint may add the state MLP its
// base lacks; it then holds it.
void LoadCheckpointWeights(const CheckpointInfo& info, const pi05::Pi05Config& expected,
                           pi05::Pi05ModelImpl& model, correction::FutureCorrectionImpl* correction,
                           bool new_state_mlp = false);

// The checkpoint's own config, weights, norm stats and tokenizer as a ready policy (correction
// module attached when the checkpoint has one).
// `dev` places the model (default: CPU, fp32); the weights load on the CPU first, so a
// checkpoint gives the same policy on every device up to the device's arithmetic.
std::unique_ptr<pi05::Pi05Policy> LoadTrainedPolicy(const std::string& dir,
                                                    const pi05::DeviceOptions& dev = {});

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_CHECKPOINT_H_
