// Held-out evaluation of a trained correction module (libtorch).
//
// For every delta in 1..delta_max and every held-out frame t (stride apart) with t + delta in
// the episode: the prediction error ||mu - reducer(H_{t+delta})||_2 (over all tokens and dims,
// the paper's L_pred), the trivial "no change" error ||reducer(H_t) - reducer(H_{t+delta})||_2,
// and the Pearson correlation of the confidence kappa = -mean(log sigma^2) with the error.
#ifndef FORESIGHT_POLICY_TRAIN_EVAL_CORRECTION_H_
#define FORESIGHT_POLICY_TRAIN_EVAL_CORRECTION_H_

#include <string>
#include <vector>

#include "policy/train/demo_source.h"
#include "policy/train/train_config.h"

namespace foresight::train {

struct CorrectionEvalOptions {
  std::string checkpoint;  // an exported correction checkpoint directory
  int delta_max = 10;
  int stride = 2;          // frames between evaluated t
  int batch = 64;
  std::string device = "auto";
};

struct CorrectionEvalRow {
  int delta = 0;           // 0 = all deltas pooled
  int samples = 0;
  double pred_error = 0;     // mean ||mu - target||
  double trivial_error = 0;  // mean ||c_t - target||
  double confidence = 0;     // mean kappa
  double corr_conf_error = 0;  // Pearson(kappa, pred error)
};

// Evaluates on cfg.data's held-out episodes of `source`.
std::vector<CorrectionEvalRow> EvalCorrection(const TrainConfig& cfg, const DemoSource& source,
                                              const CorrectionEvalOptions& opts);

// The rows as a markdown report (title, provenance lines, table).
std::string CorrectionEvalMarkdown(const std::vector<CorrectionEvalRow>& rows,
                                   const CorrectionEvalOptions& opts,
                                   const std::string& provenance);

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_EVAL_CORRECTION_H_
