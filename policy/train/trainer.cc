#include "policy/train/trainer.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/paths.h"
#include "core/progress.h"
#include "core/rng.h"
#include "policy/correction/correction.h"
#include "policy/engine/cpu_threads.h"
#include "policy/pi05/flow_matching.h"
#include "policy/pi05/init.h"
#include "policy/pi05/pi05_model.h"
#include "policy/train/batch_queue.h"
#include "policy/train/checkpoint.h"
#include "policy/train/model_config_yaml.h"
#include "policy/train/optimizer.h"
#include "policy/train/prefix_cache.h"
#include "policy/train/torch_helpers.h"

namespace foresight::train {

namespace fs = std::filesystem;

double LearningRate(const OptimConfig& o, std::int64_t step, std::int64_t total) {
  if (step < o.warmup_steps) return o.lr * static_cast<double>(step + 1) / o.warmup_steps;
  const double span = std::max<std::int64_t>(1, total - o.warmup_steps);
  const double p = std::min(1.0, static_cast<double>(step - o.warmup_steps) / span);
  const double lo = o.lr * o.min_lr_ratio;
  return lo + (o.lr - lo) * 0.5 * (1.0 + std::cos(M_PI * p));
}

std::unique_ptr<DemoSource> LoadTrainingDemos(const TrainConfig& cfg) {
  auto files = FindDemoFiles(cfg.data.paths);
  FS_CHECK(!files.empty(), cfg.source, ": no *_demo.hdf5 files under data.paths");
  if (cfg.data.max_tasks > 0 && static_cast<int>(files.size()) > cfg.data.max_tasks)
    files.resize(cfg.data.max_tasks);
  return LoadHdf5Demos(files, cfg.data.max_episodes_per_task, cfg.data.load_threads);
}

bool PlotLossCurve(const std::string& csv, const std::string& png, const std::string& title) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "gnuplot not found: no %s (plot later: foresight train plot)\n",
                 png.c_str());
    return false;
  }
  const std::string script = png + ".gp";
  {
    std::ofstream gp(script);
    gp << "set terminal pngcairo size 900,500\nset output '" << png << "'\n"
       << "set datafile separator ','\nset key autotitle columnhead\nset logscale y\n"
       << "set xlabel 'step'\nset ylabel 'loss'\nset grid\nset title '" << title << "' noenhanced\n"
       << "plot '" << csv << "' using 1:2 with lines lw 2 title 'loss'\n";
  }
  const int rc = std::system(("gnuplot '" + script + "' 2>/dev/null").c_str());
  fs::remove(script);
  if (rc != 0) {
    // pngcairo may be missing in gnuplot-nox builds; the plain png terminal always exists.
    std::ofstream gp(script);
    gp << "set terminal png size 900,500\nset output '" << png << "'\n"
       << "set datafile separator ','\nset logscale y\nset xlabel 'step'\nset ylabel 'loss'\n"
       << "set grid\nset title '" << title << "' noenhanced\n"
       << "plot '" << csv << "' every ::1 using 1:2 with lines title 'loss'\n";
    gp.close();
    const int rc2 = std::system(("gnuplot '" + script + "'").c_str());
    fs::remove(script);
    if (rc2 != 0) return false;
  }
  return true;
}

namespace {

bool IsCorrection(TrainMode m) {
  return m == TrainMode::kCorrectionStage1 || m == TrainMode::kCorrectionStage2;
}

bool StartsWith(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

// The delta export against export_base comes only at the end of the run, after all its
// training, so a missing base is caught first.
void CheckExportBase(const TrainConfig& cfg) {
  if (cfg.export_base.empty()) return;
  const std::string base = RepoPath(cfg.export_base) + "/model.safetensors";
  FS_CHECK(fs::exists(base), cfg.source, ": export_base '", cfg.export_base,
           "' holds no model.safetensors (looked for ", base,
           "); the run's delta export at its end reads it");
}

// The checkpoints a run reads, checked before its demos load (minutes on a big set).
void CheckCheckpointInputs(const TrainConfig& cfg) {
  if (!cfg.init_from.empty()) ReadCheckpointInfo(cfg.init_from);
  CheckExportBase(cfg);
}

weights::DType ExportDType(const std::string& s) {
  if (s == "f16") return weights::DType::kF16;
  if (s == "bf16") return weights::DType::kBF16;
  return weights::DType::kF32;
}

class Trainer {
 public:
  Trainer(const TrainConfig& cfg, const DemoSource& source, const RunOptions& opts)
      : cfg_(cfg), source_(source), opts_(opts), device_(PickDevice(cfg.device)) {
    CheckExportBase(cfg_);  // init_from is read by BuildModels, before any training
    if (cfg_.torch_threads > 0) engine::SetCpuThreads(cfg_.torch_threads);
    out_dir_ = opts.out_dir.empty() ? RepoPath("results/train/" + cfg.run) : opts.out_dir;
    state_dir_ = opts.state_dir.empty() ? out_dir_ + "/state" : opts.state_dir;
    export_dir_ = opts.export_dir.empty() ? out_dir_ + "/checkpoint" : opts.export_dir;
    autocast_ = cfg_.bf16_autocast && device_.is_cuda();
    BuildModels();
    BuildData();
    SelectTrainable();
  }

  RunSummary Run();

 private:
  void BuildModels();
  void BuildData();
  void SelectTrainable();
  std::pair<torch::Tensor, torch::Tensor> Loss(const Batch& b, std::int64_t step);
  // Stage 1 under correction.predicted_future: true_tokens [B, T', D] with a seeded fraction of
  // the rows replaced by the correction module's prediction from c_t = reducer(H_t) of the
  // frame at t.
  torch::Tensor MixPredictedFuture(const Batch& b, std::int64_t step,
                                   const torch::Tensor& true_tokens, const torch::Tensor& c_t,
                                   const torch::Tensor& delta);
  void SaveState(std::int64_t step);
  std::int64_t LoadState();
  void Export(std::int64_t step);
  void UpdateEma(std::int64_t step);
  // fit_schedule: the step count that fits the budget, from `per_step_s` at `step` after
  // `elapsed_s` of the budget.
  void FitSchedule(std::int64_t step, double per_step_s, double elapsed_s);

  TrainConfig cfg_;
  const DemoSource& source_;
  RunOptions opts_;
  torch::Device device_;
  bool autocast_ = false;
  std::string out_dir_, state_dir_, export_dir_;
  pi05::Pi05Config mcfg_;
  pi05::Pi05Model model_{nullptr};
  correction::FutureCorrection corr_{nullptr};
  preprocess::NormStatsSet stats_;
  text::TokenizerConfig tokenizer_;
  std::vector<int> train_episodes_;
  std::unique_ptr<BatchMaker> maker_;
  ReducedCache cache_;
  bool use_cache_ = false;
  PrefixFrameCache prefix_cache_;
  std::vector<torch::Tensor> params_;
  std::unique_ptr<Optimizer> opt_;
  std::int64_t fitted_steps_ = 0;  // > 0 once fit_schedule has fixed cfg_.steps
};

void Trainer::BuildModels() {
  mcfg_ = pi05::LoadPi05Config(RepoPath(cfg_.model_config));
  if (cfg_.mode == TrainMode::kVlash) mcfg_.state_conditioning = true;
  if (cfg_.residual_mean) mcfg_.correction.residual_mean = true;
  std::optional<CheckpointInfo> init;  // read once: it shapes the modules and fills them
  if (!cfg_.init_from.empty()) init = ReadCheckpointInfo(cfg_.init_from);
  // A delta table, once trained, is kept by every later stage.
  if (cfg_.delta_tokens || (init && init->model_config.correction.delta_tokens))
    mcfg_.correction.delta_tokens = true;
  // So is a state MLP.
  if (cfg_.future_state || (init && init->model_config.state_conditioning))
    mcfg_.state_conditioning = true;
  const bool new_state_mlp =
      init && mcfg_.state_conditioning && !init->model_config.state_conditioning;
  tokenizer_ = text::LoadTokenizerConfig(RepoPath(cfg_.tokenizer_config));
  model_ = pi05::Pi05Model(mcfg_);
  model_->InitParameters({cfg_.seed, true});
  if (IsCorrection(cfg_.mode)) {
    FS_CHECK(mcfg_.correction.enabled, cfg_.model_config,
             ": correction training needs correction.enabled: true");
    corr_ = correction::FutureCorrection(mcfg_.correction, mcfg_.vlm.width, mcfg_.expert.width,
                                         mcfg_.action_dim, mcfg_.proprio_dim);
    corr_->InitParameters(cfg_.seed, mcfg_.init_std, true);
  }
  if (init) {
    const CheckpointInfo& info = *init;
    // Stage 2 may turn a direct head residual (the weights have the same shapes).
    const bool init_residual = info.model_config.correction.residual_mean;
    // Stage 1 trains the reducer and expert only and passes the head on as it found it.
    if (cfg_.mode == TrainMode::kCorrectionStage1 && init_residual)
      mcfg_.correction.residual_mean = true;
    FS_CHECK(!corr_ || !init_residual || mcfg_.correction.residual_mean, cfg_.init_from,
             ": its correction head is residual (correction.residual_mean: true); continue it with "
             "mode correction2 and correction.residual_mean: true");
    pi05::Pi05Config load_cfg = mcfg_;
    load_cfg.correction.residual_mean = init_residual;
    load_cfg.correction.delta_tokens = info.model_config.correction.delta_tokens;
    load_cfg.state_conditioning = info.model_config.state_conditioning;
    LoadCheckpointWeights(info, load_cfg, *model_, corr_ ? corr_.get() : nullptr, new_state_mlp);
    if (new_state_mlp) {  // the new state input adds nothing until trained
      torch::NoGradGuard no_grad;
      model_->state_mlp_out->weight.zero_();
      model_->state_mlp_out->bias.zero_();
    }
    if (corr_ && mcfg_.correction.residual_mean && !init_residual) {
      torch::NoGradGuard no_grad;
      corr_->future_head->mean_head->weight.zero_();
      corr_->future_head->mean_head->bias.zero_();
    }
    FS_CHECK(cfg_.predicted_future == 0 || info.has_correction, cfg_.init_from,
             ": correction.predicted_future needs a trained correction module "
             "(correction.safetensors); this checkpoint has none");
    stats_ = info.norm_stats;  // later stages keep the first stage's normalisation
    FS_CHECK(cfg_.mode != TrainMode::kCorrectionStage2 || info.has_correction, cfg_.init_from,
             ": stage 2 needs a stage-1 checkpoint (with correction.safetensors)");
  }
  model_->to(device_);
  if (corr_) corr_->to(device_);
}

void Trainer::BuildData() {
  train_episodes_ = TrainEpisodes(source_, cfg_.data.held_out_episodes);
  if (stats_.empty()) stats_ = ComputeDemoNormStats(source_, train_episodes_);
  const bool stage2 = cfg_.mode == TrainMode::kCorrectionStage2;
  std::int64_t frames = 0;
  for (int e : train_episodes_) frames += source_.episode(e).length();
  // Caching reducer(H) costs one VLM call per frame; on-the-fly costs two per sample.
  use_cache_ = stage2 && cfg_.cache_hidden && 2 * cfg_.steps * cfg_.batch_size > frames;
  maker_ = std::make_unique<BatchMaker>(source_, train_episodes_, cfg_, mcfg_, stats_, tokenizer_,
                                        /*need_images=*/!use_cache_ && !cfg_.cache_prefix);
}

void Trainer::SelectTrainable() {
  for (auto& p : model_->parameters()) p.set_requires_grad(false);
  if (corr_)
    for (auto& p : corr_->parameters()) p.set_requires_grad(false);
  auto take = [&](torch::Tensor& p) {
    p.set_requires_grad(true);
    params_.push_back(p);
  };
  switch (cfg_.mode) {
    case TrainMode::kBc:
    case TrainMode::kVlash:
    case TrainMode::kCorrectionStage1: {
      const bool stage1 = cfg_.mode == TrainMode::kCorrectionStage1;
      const bool freeze_vlm = stage1 ? !cfg_.train_vlm : cfg_.expert_only;
      const bool freeze_vision = stage1 || cfg_.expert_only;
      for (auto& kv : model_->named_parameters()) {
        const std::string& n = kv.key();
        const bool vision = n.find(".vision_tower.") != std::string::npos;
        const bool vlm = StartsWith(n, "paligemma_with_expert.paligemma.") && !vision;
        if ((vision && freeze_vision) || (vlm && freeze_vlm)) continue;
        take(kv.value());
      }
      if (stage1)
        for (auto& kv : corr_->named_parameters())
          if ((cfg_.train_reducer && StartsWith(kv.key(), "token_reducer.")) ||
              StartsWith(kv.key(), "delta_embed."))
            take(kv.value());
      break;
    }
    case TrainMode::kCorrectionStage2:
      // The delta table belongs to the expert (stage 1): no stage-2 loss reaches it, so it
      // would only decay.
      for (auto& kv : corr_->named_parameters())
        if (!StartsWith(kv.key(), "token_reducer.") && !StartsWith(kv.key(), "delta_embed."))
          take(kv.value());
      break;
  }
  FS_CHECK(!params_.empty(), "no trainable parameters");
  opt_ = MakeOptimizer(cfg_.optim, params_);
}

std::pair<torch::Tensor, torch::Tensor> Trainer::Loss(const Batch& b, std::int64_t step) {
  const int64_t B = b.size, H = mcfg_.chunk_len, A = mcfg_.action_dim, P = mcfg_.proprio_dim;
  const std::uint64_t s = static_cast<std::uint64_t>(step);
  CudaBf16Autocast ac(autocast_);
  if (cfg_.mode == TrainMode::kCorrectionStage2) {
    const int64_t K = mcfg_.correction.max_prefix_len;
    torch::Tensor proprio = ToTensor(b.module_state, {B, P}, device_);
    torch::Tensor committed = ToTensor(b.committed, {B, K, A}, device_);
    torch::Tensor cmask = ToBoolTensor(b.committed_mask, {B, K}, device_);
    torch::Tensor delta = ToTensor(b.delta, {B}, device_);
    correction::FutureOutput out;
    torch::Tensor target;
    if (use_cache_) {
      torch::Tensor c_t = cache_.Rows(b.samples, false, device_);
      target = cache_.Rows(b.samples, true, device_);
      out = corr_->FromReduced(c_t, proprio, committed, cmask, delta);
    } else {
      torch::Tensor h_t, h_f;
      {
        torch::NoGradGuard ng;
        h_t = model_->EncodePrefix(BatchPrefix(b, mcfg_, device_, false)).hidden;
        h_f = model_->EncodePrefix(BatchPrefix(b, mcfg_, device_, true)).hidden;
      }
      target = corr_->Target(h_f);
      out = corr_->forward(h_t, proprio, committed, cmask, delta);
    }
    torch::Tensor mu = out.mu.to(torch::kFloat32), lv = out.logvar.to(torch::kFloat32);
    target = target.to(torch::kFloat32);
    if (cfg_.confidence_loss == "nll") {
      torch::Tensor l = correction::GaussianNll(mu, lv, target);
      torch::Tensor pred = (mu - target).flatten(1).norm(2, 1).mean();
      return {l, pred.detach()};
    }
    auto [total, pred] = correction::PaperConfidenceLoss(mu, lv, target, cfg_.confidence_lambda);
    return {total, pred.detach()};
  }
  torch::Tensor actions = ToTensor(b.actions, {B, H, A}, device_);
  torch::Tensor mask = ToTensor(b.step_mask, {B, H}, device_);
  Rng trng(SeedFor({cfg_.seed, s, 0xF10u}));
  auto times = pi05::SampleFlowTimes(trng, static_cast<int>(B));
  std::vector<float> tf(times.begin(), times.end());
  torch::Tensor t = ToTensor(tf, {B}, device_);
  torch::Tensor noise = pi05::SeededNormal(SeedFor({cfg_.seed, s, 0x401u}), {B, H, A}).to(device_);
  pi05::SuffixConditioning cond;
  if (mcfg_.state_conditioning) cond.state = ToTensor(b.state, {B, P}, device_);
  torch::Tensor delta;  // stage 1: how far ahead of the images the future tokens lie
  const bool stage1 = cfg_.mode == TrainMode::kCorrectionStage1;
  const bool logged = (step + 1) % cfg_.log_every == 0;
  // Stage 1: reducer(H_t) of the stale frame, no grad, for the module's prediction
  // (predicted_future) and for the stale-token loss of logged steps; computed once for both.
  torch::Tensor c_t;
  if (stage1 && (cfg_.predicted_future > 0 || logged)) {
    torch::NoGradGuard ng;
    c_t = corr_->token_reducer->forward(
        cfg_.cache_prefix ? prefix_cache_.CurrentHidden(b.samples, device_)
                          : model_->EncodePrefix(BatchPrefix(b, mcfg_, device_, false)).hidden);
  }
  if (stage1) {
    delta = ToTensor(b.delta, {B}, device_);
    torch::Tensor h_f;
    if (cfg_.cache_prefix) {
      h_f = prefix_cache_.FutureHidden(b.samples, device_);
    } else {
      torch::NoGradGuard ng;
      h_f = model_->EncodePrefix(BatchPrefix(b, mcfg_, device_, true)).hidden;
    }
    torch::Tensor tokens = corr_->token_reducer->forward(h_f);
    if (cfg_.predicted_future > 0) tokens = MixPredictedFuture(b, step, tokens, c_t, delta);
    cond.future = corr_->ExpertTokens(tokens, delta);
  }
  auto flow_loss = [&](const pi05::SuffixConditioning& c) {
    return cfg_.cache_prefix ? model_->FlowMatchingLoss(prefix_cache_.Rows(b.samples, device_),
                                                        actions, noise, t, c, mask)
                             : model_->FlowMatchingLoss(BatchPrefix(b, mcfg_, device_, false),
                                                        actions, noise, t, c, mask);
  };
  torch::Tensor loss = flow_loss(cond);
  torch::Tensor aux;
  if (stage1 && logged) {
    // On logged steps: the same loss (same noise and times) with reducer(H_t) of the stale frame
    // in place of the future tokens (reducer(H_{t+delta}), or the predicted_future mix).
    // aux = stale - trained-on is how much the expert reads the future tokens; near 0 it
    // ignores them and can only predict a chunk averaged over delta.
    // Without cache_prefix this costs two more VLM forwards on logged steps only. Under
    // future_mask: jetson_pi the prefix attends to the future tokens, so the two losses cannot
    // share it; under consistent (the shipped configs) one EncodePrefix could serve both, not
    // done here as it would split the loss path by mask mode for ~2% of a logged step.
    torch::NoGradGuard ng;
    pi05::SuffixConditioning stale = cond;
    stale.future = corr_->ExpertTokens(c_t, delta);
    aux = (flow_loss(stale) - loss.detach()).to(torch::kFloat32);
  }
  return {loss.to(torch::kFloat32), aux};
}

torch::Tensor Trainer::MixPredictedFuture(const Batch& b, std::int64_t step,
                                          const torch::Tensor& true_tokens,
                                          const torch::Tensor& c_t, const torch::Tensor& delta) {
  const int64_t B = b.size, A = mcfg_.action_dim, P = mcfg_.proprio_dim;
  const int64_t K = mcfg_.correction.max_prefix_len;
  std::vector<std::uint8_t> pick(B);
  Rng rng(SeedFor({cfg_.seed, static_cast<std::uint64_t>(step), 0x93EDu}));
  for (auto& p : pick) p = rng.Uniform() < cfg_.predicted_future ? 1 : 0;
  torch::Tensor mu;
  {
    // The module is init_from's and frozen: the expert learns to read its predictions, the
    // module is not pulled toward what suits the expert.
    torch::NoGradGuard ng;
    mu = corr_
             ->FromReduced(c_t, ToTensor(b.module_state, {B, P}, device_),
                           ToTensor(b.committed, {B, K, A}, device_),
                           ToBoolTensor(b.committed_mask, {B, K}, device_), delta)
             .mu.to(true_tokens.dtype());
  }
  torch::Tensor m = ToBoolTensor(pick, {B, 1, 1}, device_);
  return torch::where(m, mu, true_tokens);
}

void Trainer::UpdateEma(std::int64_t step) {
  if (cfg_.optim.ema_decay <= 0) return;
  // Warm-up of the decay so early exports are not dominated by the random init.
  opt_->UpdateEma(std::min(cfg_.optim.ema_decay, (1.0 + step) / (10.0 + step)));
}

void Trainer::FitSchedule(std::int64_t step, double per_step_s, double elapsed_s) {
  // Kept back for the final state save and export (20 s, or a tenth of a short budget), and
  // 5% for the periodic state saves and logging the timed window did not see.
  const double budget_s = opts_.max_minutes * 60.0;
  const double export_s = std::min(20.0, 0.1 * budget_s), kSlack = 0.95;
  const double left_s = budget_s - elapsed_s - export_s;
  const auto fit = step + static_cast<std::int64_t>(std::max(0.0, left_s) * kSlack / per_step_s);
  fitted_steps_ = std::clamp<std::int64_t>(fit, step + 1, cfg_.steps);
  std::fprintf(stderr, "schedule fitted to %lld of %lld steps (%.1f ms a step, %.0f s left)\n",
               static_cast<long long>(fitted_steps_), static_cast<long long>(cfg_.steps),
               per_step_s * 1e3, left_s);
  cfg_.steps = fitted_steps_;
}

void Trainer::SaveState(std::int64_t step) {
  fs::create_directories(state_dir_);
  torch::serialize::OutputArchive ar;
  torch::serialize::OutputArchive m;
  model_->save(m);
  ar.write("model", m);
  if (corr_) {
    torch::serialize::OutputArchive c;
    corr_->save(c);
    ar.write("correction", c);
  }
  opt_->Save(ar);
  ar.write("step", torch::tensor(static_cast<int64_t>(step)));
  if (fitted_steps_ > 0) ar.write("fitted_steps", torch::tensor(fitted_steps_));
  const std::string path = state_dir_ + "/state.pt";
  ar.save_to(path + ".tmp");
  fs::rename(path + ".tmp", path);
  std::ofstream meta(state_dir_ + "/state.yaml");
  meta << "step: " << step << "\nmode: " << TrainModeName(cfg_.mode) << "\n"
       << "config: |\n";
  std::istringstream ys(TrainConfigToYaml(cfg_));
  for (std::string line; std::getline(ys, line);) meta << "  " << line << "\n";
}

std::int64_t Trainer::LoadState() {
  const std::string path = state_dir_ + "/state.pt";
  if (!opts_.resume || !fs::exists(path)) return 0;
  torch::serialize::InputArchive ar;
  ar.load_from(path, device_);
  torch::serialize::InputArchive m;
  ar.read("model", m);
  model_->load(m);
  if (corr_) {
    torch::serialize::InputArchive c;
    ar.read("correction", c);
    corr_->load(c);
  }
  opt_->Load(ar, path);
  torch::Tensor st, fitted;
  ar.read("step", st);
  const std::int64_t step = st.item<int64_t>();
  if (ar.try_read("fitted_steps", fitted)) {
    fitted_steps_ = fitted.item<int64_t>();
    FS_CHECK(fitted_steps_ > 0 && fitted_steps_ <= cfg_.steps, path, ": fitted step count ",
             fitted_steps_, " outside 1..", cfg_.steps, " (the config's steps)");
    cfg_.steps = fitted_steps_;
    std::fprintf(stderr, "schedule fitted earlier to %lld steps (kept on resume)\n",
                 static_cast<long long>(fitted_steps_));
  }
  FS_CHECK(step >= 0 && step <= cfg_.steps, path, ": saved step ", step, " outside 0..",
           cfg_.steps);
  return step;
}

void Trainer::Export(std::int64_t step) {
  torch::NoGradGuard ng;
  const bool ema = cfg_.optim.ema_decay > 0;
  if (ema) opt_->SwapEma();
  std::map<std::string, std::string> md;
  md["foresight.train_config"] = TrainConfigToYaml(cfg_);
  md["foresight.tokenizer_config"] = cfg_.tokenizer_config;
  md["foresight.data_hash"] = source_.Fingerprint();
  md["foresight.steps"] = std::to_string(step);
  md["foresight.planned_steps"] = std::to_string(cfg_.steps);
  md["foresight.mode"] = TrainModeName(cfg_.mode);
  md["foresight.git_revision"] = GitRevision();
  md["foresight.command"] = opts_.command_line;
  md["foresight.weights"] = ema ? "ema" : "raw";
  md["foresight.init_from"] = cfg_.init_from;
  model_->to(torch::kCPU);
  if (corr_) corr_->to(torch::kCPU);
  ExportCheckpoint(export_dir_, *model_, corr_ ? corr_.get() : nullptr, mcfg_, stats_, md,
                   ExportDType(cfg_.export_dtype),
                   cfg_.export_base.empty() ? "" : RepoPath(cfg_.export_base));
  model_->to(device_);
  if (corr_) corr_->to(device_);
  opt_->Rebind();
  if (ema) opt_->SwapEma();
}

// Keeps the CSV rows of steps before `step` (a resumed run rewrites what the killed one logged
// after its last checkpoint).
void TrimCsv(const std::string& path, std::int64_t step) {
  std::ifstream in(path);
  if (!in.good()) return;
  std::vector<std::string> keep;
  std::string line;
  while (std::getline(in, line)) {
    if (keep.empty()) {
      keep.push_back(line);
      continue;
    }
    if (std::atoll(line.c_str()) <= step) keep.push_back(line);
  }
  in.close();
  std::ofstream out(path, std::ios::trunc);
  for (const auto& l : keep) out << l << "\n";
}

RunSummary Trainer::Run() {
  RunSummary sum;
  sum.export_dir = export_dir_;
  fs::create_directories(out_dir_);
  const std::int64_t start = LoadState();
  sum.start_step = start;
  const std::string csv = out_dir_ + "/log.csv";
  if (start == 0) {
    std::ofstream(csv, std::ios::trunc) << "step,loss,lr,grad_norm,samples_per_s,aux\n";
  } else {
    TrimCsv(csv, start);
  }
  if (start >= cfg_.steps) {
    sum.end_step = start;
    sum.planned_steps = cfg_.steps;
    sum.finished = fs::exists(export_dir_ + "/model.safetensors");
    if (!sum.finished) Export(start);
    sum.finished = true;
    return sum;
  }
  if (use_cache_) {
    std::fprintf(stderr, "caching reducer(H) of %zu training episodes\n", train_episodes_.size());
    cache_ = BuildReducedCache(*model_, *corr_, *maker_, source_, train_episodes_, 64, device_,
                               autocast_, opts_.progress);
  }
  if (cfg_.cache_prefix) {
    // The weights it reads are frozen, so a resumed run rebuilds the same cache.
    const bool stage1 = cfg_.mode == TrainMode::kCorrectionStage1;
    std::fprintf(stderr, "caching the prefix of %zu training episodes\n", train_episodes_.size());
    prefix_cache_ = PrefixFrameCache::Build(*model_, *maker_, source_, train_episodes_, 64, device_,
                                            autocast_, /*keep_hidden=*/stage1, opts_.progress);
    std::fprintf(stderr, "prefix cache: %lld frames, %.0f MB\n",
                 static_cast<long long>(prefix_cache_.frames()), prefix_cache_.bytes() / 1e6);
  }
  model_->train();
  if (corr_) corr_->train();
  std::ofstream log(csv, std::ios::app);
  log << std::setprecision(8);
  auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - opts_.started).count();
  };
  std::unique_ptr<Progress> bar;
  if (opts_.progress)
    bar = std::make_unique<Progress>(StrCat("train ", TrainModeName(cfg_.mode)), cfg_.steps, start);
  BatchQueue queue(*maker_, start, cfg_.steps, cfg_.workers, cfg_.prefetch_batches);
  // The window's sums stay on the device and are read back only at a log row or a state save,
  // so a step queues its kernels without waiting for the last one to finish.
  const auto f64 = torch::TensorOptions().dtype(torch::kFloat64).device(device_);
  torch::Tensor win_loss = torch::zeros({}, f64), win_aux = torch::zeros({}, f64),
                win_gn = torch::zeros({}, f64);
  int win_n = 0, win_aux_n = 0;  // aux: every step in stage 2, logged steps only in stage 1
  double shown_loss = 0;         // the progress bar's: the last window's mean
  // The window's mean loss (0 for an empty window); a non-finite one is caught before its
  // weights are logged or saved.
  auto check_window = [&](std::int64_t end_step) {
    if (win_n == 0) return 0.0;
    const double mean = win_loss.item<double>() / win_n;
    FS_CHECK(std::isfinite(mean), "loss is ", mean, " in steps ", end_step - win_n, "..",
             end_step - 1, " (run ", cfg_.run, ")");
    return mean;
  };
  bool first_window = true;
  auto win_t0 = std::chrono::steady_clock::now();
  // fit_schedule times steps [fit_from, fit_at), inside the warm-up, whose learning rate does
  // not depend on the step count.
  const std::int64_t fit_at = std::min<std::int64_t>(cfg_.optim.warmup_steps, 300);
  const std::int64_t fit_from = fit_at / 3;
  const bool fit = opts_.fit_schedule && fitted_steps_ == 0 && start == 0;
  if (opts_.fit_schedule && fitted_steps_ == 0 && start > 0)
    std::fprintf(stderr, "--fit-schedule: this run was started without it; keeping %lld steps\n",
                 static_cast<long long>(cfg_.steps));
  if (fit) {
    FS_CHECK(opts_.max_minutes > 0, cfg_.source, ": fitting the schedule needs --max-minutes");
    FS_CHECK(fit_at >= 30, cfg_.source,
             ": fitting the schedule times the warm-up, so optim.warmup_steps must be at "
             "least 30, got ",
             cfg_.optim.warmup_steps);
  }
  double fit_t0 = 0;
  std::int64_t step = start;
  for (; step < cfg_.steps; ++step) {
    if (fit && step == fit_from) fit_t0 = elapsed_s();
    if (fit && step == fit_at) {
      const double now = elapsed_s();
      FitSchedule(step, (now - fit_t0) / static_cast<double>(fit_at - fit_from), now);
      if (bar)
        bar = std::make_unique<Progress>(StrCat("train ", TrainModeName(cfg_.mode)), cfg_.steps,
                                         step);
      if (step >= cfg_.steps) break;
    }
    if (opts_.stop_at_step > 0 && step >= opts_.stop_at_step) break;
    if (opts_.max_minutes > 0 && elapsed_s() > opts_.max_minutes * 60.0) break;
    if (opts_.interrupt != nullptr && opts_.interrupt->load()) {
      sum.interrupted = true;
      break;
    }
    Batch b = queue.Next();
    FS_CHECK(b.step == step, "batch order broken: got ", b.step, " for step ", step);
    const double lr = LearningRate(cfg_.optim, step, cfg_.steps);
    opt_->ZeroGrad();
    auto [loss, aux] = Loss(b, step);
    loss.backward();
    win_gn.add_(opt_->ClipGradNorm(cfg_.optim.grad_clip_norm));
    opt_->Step(lr);
    UpdateEma(step);
    win_loss.add_(loss.detach());
    if (aux.defined()) {
      win_aux.add_(aux.detach());
      ++win_aux_n;
    }
    ++win_n;
    const bool last = step + 1 == cfg_.steps;
    if ((step + 1) % cfg_.log_every == 0 || last) {
      const double mean_loss = check_window(step + 1);
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - win_t0).count();
      const double sps = win_n * cfg_.batch_size / std::max(dt, 1e-9);
      const double mean_aux = win_aux_n > 0 ? win_aux.item<double>() / win_aux_n : 0.0;
      log << step + 1 << "," << mean_loss << "," << lr << "," << win_gn.item<double>() / win_n
          << "," << sps << "," << mean_aux << "\n";
      log.flush();
      if (first_window) sum.first_loss = mean_loss;
      first_window = false;
      sum.last_loss = shown_loss = mean_loss;
      sum.last_aux = mean_aux;
      sum.samples_per_s = sps;
      win_loss.zero_();
      win_aux.zero_();
      win_gn.zero_();
      win_n = win_aux_n = 0;
      win_t0 = std::chrono::steady_clock::now();
    }
    if (bar) {
      char status[96];
      std::snprintf(status, sizeof(status), "loss %.4f  %.0f samples/s", shown_loss,
                    sum.samples_per_s);
      bar->Advance(1, status);
    }
    if ((step + 1) % cfg_.checkpoint_every == 0 && !last) {
      check_window(step + 1);
      SaveState(step + 1);
    }
  }
  check_window(step);
  if (bar) bar->Finish();
  sum.end_step = step;
  sum.planned_steps = cfg_.steps;
  SaveState(step);
  if (step == cfg_.steps) {
    Export(step);
    sum.finished = true;
    PlotLossCurve(csv, out_dir_ + "/loss.png",
                  StrCat(cfg_.run, " (", TrainModeName(cfg_.mode), ")"));
  } else {
    std::fprintf(stderr, "stopped at step %lld of %lld; continue with --resume\n",
                 static_cast<long long>(step), static_cast<long long>(cfg_.steps));
    if (opts_.export_on_stop) {
      Export(step);
      PlotLossCurve(csv, out_dir_ + "/loss.png",
                    StrCat(cfg_.run, " (", TrainModeName(cfg_.mode), ", stopped at ", step, ")"));
      std::fprintf(stderr, "exported the weights of step %lld to %s (--export-on-stop)\n",
                   static_cast<long long>(step), export_dir_.c_str());
    }
  }
  return sum;
}

}  // namespace

RunSummary Train(const TrainConfig& cfg, const DemoSource& source, const RunOptions& opts) {
  Trainer t(cfg, source, opts);
  return t.Run();
}

RunSummary Train(const TrainConfig& cfg, const RunOptions& opts) {
  CheckCheckpointInputs(cfg);
  auto source = LoadTrainingDemos(cfg);
  return Train(cfg, *source, opts);
}

}  // namespace foresight::train
