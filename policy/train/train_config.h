// Typed training configuration (configs/train/*.yaml), torch-free.
//
// One file describes one run: which model config, which demonstrations, the optimiser and
// schedule, the data pipeline and the mode-specific options (VLASH offsets, correction stages).
// `--set key=value` overrides are applied to the YAML before parsing (dotted keys allowed), so
// every error names the file, the line and the field.
#ifndef FORESIGHT_POLICY_TRAIN_TRAIN_CONFIG_H_
#define FORESIGHT_POLICY_TRAIN_TRAIN_CONFIG_H_

#include <cstdint>
#include <string>
#include <vector>

namespace foresight::train {

enum class TrainMode {
  kBc,                // behaviour cloning, flow-matching loss
  kVlash,             // BC with state conditioning and random offsets (VLASH)
  kCorrectionStage1,  // reducer + expert on reducer(H_{t+delta}) of the true future
  kCorrectionStage2,  // correction module: predict reducer(H_{t+delta}) from H_t, q_t, actions
};
// "bc", "vlash", "correction1", "correction2"; throws otherwise.
TrainMode ParseTrainMode(const std::string& name);
const char* TrainModeName(TrainMode mode);

// Which demonstrations to read.
struct DataConfig {
  // HDF5 files or directories holding *_demo.hdf5 (searched recursively); relative paths
  // resolve against the repository root.
  std::vector<std::string> paths{"data"};
  int max_tasks = 0;              // 0 = all files found (sorted by path)
  int max_episodes_per_task = 0;  // 0 = all
  int held_out_episodes = 2;      // last N episodes of each task kept out of training
  int load_threads = 4;           // HDF5 files read in parallel at start-up
};

// Light image augmentation of the time-t images (BC / VLASH only), seeded per sample.
struct AugmentConfig {
  bool enabled = true;
  int max_shift_px = 8;     // random translation (edge-replicated), both axes
  double brightness = 0.1;  // additive, in [0, 1] image units, +-
  double contrast = 0.1;    // multiplicative around the image mean, 1 +-
};

struct OptimConfig {
  double lr = 3e-4;           // peak learning rate
  double min_lr_ratio = 0.1;  // cosine decays to lr * min_lr_ratio at the last step
  int warmup_steps = 500;     // linear warm-up from 0
  double beta1 = 0.9;
  double beta2 = 0.95;
  double eps = 1e-8;
  double weight_decay = 1e-10;  // AdamW decoupled decay (Jetson-PI's value)
  double grad_clip_norm = 1.0;  // global L2 norm; <= 0 disables clipping
  double ema_decay = 0.999;     // EMA of weights, used for the exported checkpoint; 0 = off
  // true (default): one contiguous buffer for the weights, gradients and optimizer state,
  // updated in a few kernels a step (policy/train/optimizer.h). On an H100 it made a batch-256
  // step of configs/train/bc_small.yaml 22% shorter (results/perf/train_data.md); on the CPU the
  // two are equal within noise. false: torch::optim::AdamW's loop over every tensor, as the
  // checkpoints before 2026-12-25 were trained (their train_config.yaml says flat: false, or
  // nothing when they predate the field); a state saved by one is refused by the other.
  bool flat = true;
};

struct TrainConfig {
  std::string source;       // the YAML file this came from (for messages)
  std::string run = "run";  // results/train/<run>/ and the checkpoint name
  TrainMode mode = TrainMode::kBc;
  std::string model_config = "configs/model/small.yaml";
  std::string tokenizer_config = "configs/tokenizer/small.yaml";
  // A checkpoint directory (another run's export) to initialise from; required by the
  // correction stages (stage 1 starts from BC, stage 2 from stage 1).
  std::string init_from;
  // A checkpoint directory to export against (checkpoint.h: delta checkpoints): tensors equal
  // to its are left out of model.safetensors. Empty (default): a self-contained export.
  std::string export_base;
  DataConfig data;
  AugmentConfig augment;
  OptimConfig optim;
  std::int64_t steps = 1000;
  int batch_size = 32;
  std::uint64_t seed = 42;
  int workers = 2;                   // batch-making threads
  int prefetch_batches = 4;          // queue capacity
  int torch_threads = 0;             // intra-op threads; 0 = libtorch default
  std::string device = "auto";       // "cpu", "cuda" or "auto"
  bool bf16_autocast = true;         // on CUDA only; CPU always trains in fp32
  int log_every = 10;                // CSV rows, steps
  int checkpoint_every = 500;        // resumable state, steps
  std::string export_dtype = "f32";  // "f32", "f16" or "bf16" for the exported weights
  // bc / vlash: train only the action expert and its projections; the ViT and VLM stay as
  // init_from has them (stage 1 always freezes them unless correction.train_vlm).
  bool expert_only = false;
  // With the ViT and VLM frozen (expert_only, or stage 1 without train_vlm): compute each
  // training frame's prefix once (per-layer K/V; stage 1 also the final hidden states, which
  // its reducer reads) and train the expert on those, so a step costs no VLM forward. Held in
  // fp16 on the host, about 250 KB per frame for configs/model/small.yaml. The frames are not
  // augmented, so bc / vlash need augment.enabled: false (the correction stages never augment).
  bool cache_prefix = false;
  // VLASH.
  int max_offset = 10;  // k ~ U{0..max_offset}
  // Correction.
  int delta_max = 10;                     // delta ~ U{1..delta_max}
  bool train_vlm = false;                 // stage 1: also train the VLM (SigLIP always frozen)
  // Stage 1: train the token reducer with the expert (the paper's stage 1). false keeps the
  // init_from reducer, so a stage-2 correction module trained on its tokens stays valid when
  // stage 1 is continued.
  bool train_reducer = true;
  std::string confidence_loss = "paper";  // "paper": L_pred + lambda |c + L_pred|; "nll"
  double confidence_lambda = 0.1;
  bool cache_hidden = true;  // stage 2: cache reducer(H) per frame (VLM + reducer frozen)
  // Stage 2: train the head as residual (model correction.residual_mean, saved with the
  // export). An init_from head that is not residual gets a zero mean_head, so training starts
  // at the "no change" predictor. Default false: Jetson-PI's direct prediction.
  bool residual_mean = false;
  // Stage 1: give the expert the delta table (model correction.delta_tokens, saved with the
  // export); an init_from checkpoint without one starts it at zero. Default false.
  bool delta_tokens = false;
  // Stage 1: a state-conditioned expert (model state_conditioning) given the true state at
  // t + delta, as VLASH's; the foresight schedulers' future_state then feed it the estimate.
  // An init_from checkpoint without a state MLP gets one whose output layer starts at zero,
  // so the expert starts as it was. Default false (Jetson-PI's expert takes no state).
  bool future_state = false;
  // Stage 1: the fraction of samples whose future tokens are init_from's correction-module
  // prediction (from the tokens at t, q_t and a_t .. a_{t+delta-1}) instead of the true
  // reducer(H_{t+delta}), so the expert learns on what the foresight schedulers will feed it and
  // how far to trust it at each delta. The module is not trained here, so its reducer stays
  // fixed (train_reducer: false). Default 0: the paper's stage 1, true future tokens only.
  double predicted_future = 0.0;
};

// Reads `path` with `overrides` ("a.b=value") applied; unknown fields and bad values throw
// foresight::Error naming file:line:field.
TrainConfig LoadTrainConfig(const std::string& path,
                            const std::vector<std::string>& overrides = {});

// The config as YAML (every field, resolved), for provenance.
std::string TrainConfigToYaml(const TrainConfig& cfg);

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_TRAIN_CONFIG_H_
