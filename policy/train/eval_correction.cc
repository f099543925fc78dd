#include "policy/train/eval_correction.h"

#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "core/paths.h"
#include "policy/train/batch_maker.h"
#include "policy/train/checkpoint.h"
#include "policy/train/torch_helpers.h"

namespace foresight::train {

namespace {

double Pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  if (n < 2) return 0;
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= n;
  my /= n;
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0;
}

}  // namespace

std::vector<CorrectionEvalRow> EvalCorrection(const TrainConfig& cfg_in, const DemoSource& source,
                                              const CorrectionEvalOptions& opts) {
  torch::Device device = PickDevice(opts.device);
  CheckpointInfo info = ReadCheckpointInfo(opts.checkpoint);
  FS_CHECK(info.has_correction, opts.checkpoint, ": no correction.safetensors to evaluate");
  const pi05::Pi05Config& mcfg = info.model_config;
  pi05::Pi05Model model(mcfg);
  correction::FutureCorrection corr(mcfg.correction, mcfg.vlm.width, mcfg.expert.width,
                                    mcfg.action_dim, mcfg.proprio_dim);
  LoadCheckpointWeights(info, mcfg, *model, corr.get());
  model->to(device);
  corr->to(device);
  model->eval();
  corr->eval();
  TrainConfig cfg = cfg_in;
  cfg.mode = TrainMode::kCorrectionStage2;
  std::vector<int> held = HeldOutEpisodes(source, cfg.data.held_out_episodes);
  FS_CHECK(!held.empty(), "no held-out episodes (data.held_out_episodes = ",
           cfg.data.held_out_episodes, ")");
  auto tok = text::LoadTokenizerConfig(RepoPath(info.tokenizer_config));
  BatchMaker maker(source, held, cfg, mcfg, info.norm_stats, tok);
  ReducedCache cache =
      BuildReducedCache(*model, *corr, maker, source, held, opts.batch, device, false, true);
  const auto st = preprocess::GetStats(info.norm_stats, "state");
  const auto at = preprocess::GetStats(info.norm_stats, "actions");
  const int P = mcfg.proprio_dim, A = mcfg.action_dim, K = mcfg.correction.max_prefix_len;
  const int dmax = std::min(opts.delta_max, K);
  std::vector<CorrectionEvalRow> rows;
  std::vector<double> all_conf, all_err;
  CorrectionEvalRow pooled;
  torch::NoGradGuard ng;
  for (int delta = 1; delta <= dmax; ++delta) {
    std::vector<SampleAlignment> samples;
    for (int e : held) {
      const int len = source.episode(e).length();
      for (int t = 0; t + delta < len; t += std::max(1, opts.stride))
        samples.push_back(AlignCorrection(e, t, delta, len, mcfg.chunk_len));
    }
    CorrectionEvalRow row;
    row.delta = delta;
    std::vector<double> conf, err;
    for (size_t s0 = 0; s0 < samples.size(); s0 += opts.batch) {
      const size_t n = std::min<size_t>(opts.batch, samples.size() - s0);
      std::vector<SampleAlignment> part(samples.begin() + s0, samples.begin() + s0 + n);
      std::vector<float> q(n * P, 0.f), act(n * K * A, 0.f), dl(n, static_cast<float>(delta));
      std::vector<std::uint8_t> mask(n * K, 0);
      for (size_t i = 0; i < n; ++i) {
        const DemoEpisode& ep = source.episode(part[i].episode);
        auto qs = StateToModel(ep.proprio[part[i].state_t], st, P);
        std::copy(qs.begin(), qs.end(), q.begin() + i * P);
        for (size_t j = 0; j < part[i].committed_frames.size(); ++j) {
          auto a = ActionToModel(ep.actions[part[i].committed_frames[j]], at, A);
          std::copy(a.begin(), a.end(), act.begin() + (i * K + j) * A);
          mask[i * K + j] = 1;
        }
      }
      const int64_t N = static_cast<int64_t>(n);
      torch::Tensor c_t = cache.Rows(part, false, device);
      torch::Tensor target = cache.Rows(part, true, device);
      auto out =
          corr->FromReduced(c_t, ToTensor(q, {N, P}, device), ToTensor(act, {N, K, A}, device),
                            ToBoolTensor(mask, {N, K}, device), ToTensor(dl, {N}, device));
      torch::Tensor pe = (out.mu.to(torch::kFloat32) - target).flatten(1).norm(2, 1).cpu();
      torch::Tensor te = (c_t - target).flatten(1).norm(2, 1).cpu();
      torch::Tensor kc = correction::Confidence(out.logvar.to(torch::kFloat32)).cpu();
      for (int64_t i = 0; i < N; ++i) {
        err.push_back(pe[i].item<double>());
        conf.push_back(kc[i].item<double>());
        row.trivial_error += te[i].item<double>();
      }
    }
    row.samples = static_cast<int>(err.size());
    if (row.samples > 0) {
      for (size_t i = 0; i < err.size(); ++i) row.pred_error += err[i], row.confidence += conf[i];
      row.pred_error /= row.samples;
      row.confidence /= row.samples;
      row.trivial_error /= row.samples;
    }
    row.corr_conf_error = Pearson(conf, err);
    pooled.samples += row.samples;
    pooled.pred_error += row.pred_error * row.samples;
    pooled.trivial_error += row.trivial_error * row.samples;
    pooled.confidence += row.confidence * row.samples;
    all_conf.insert(all_conf.end(), conf.begin(), conf.end());
    all_err.insert(all_err.end(), err.begin(), err.end());
    rows.push_back(row);
  }
  if (pooled.samples > 0) {
    pooled.pred_error /= pooled.samples;
    pooled.trivial_error /= pooled.samples;
    pooled.confidence /= pooled.samples;
  }
  pooled.corr_conf_error = Pearson(all_conf, all_err);
  rows.push_back(pooled);
  return rows;
}

std::string CorrectionEvalMarkdown(const std::vector<CorrectionEvalRow>& rows,
                                   const CorrectionEvalOptions& opts,
                                   const std::string& provenance) {
  std::ostringstream o;
  o << "# Correction module on held-out demonstrations\n\n" << provenance << "\n\n"
    << "Checkpoint: `" << opts.checkpoint << "`, frames every " << opts.stride
    << " steps. Errors are L2 norms over all compressed tokens and dims (the paper's L_pred); "
       "\"no change\" predicts reducer(H_t) for reducer(H_{t+delta}). corr = Pearson(confidence, "
       "prediction error), expected negative.\n\n"
    << "| delta | samples | prediction error | no-change error | ratio | mean confidence | corr |\n"
    << "|---|---|---|---|---|---|---|\n";
  char buf[256];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof(buf), "| %s | %d | %.4f | %.4f | %.3f | %.3f | %+.3f |\n",
                  r.delta == 0 ? "all" : std::to_string(r.delta).c_str(), r.samples, r.pred_error,
                  r.trivial_error, r.trivial_error > 0 ? r.pred_error / r.trivial_error : 0.0,
                  r.confidence, r.corr_conf_error);
    o << buf;
  }
  return o.str();
}

}  // namespace foresight::train
