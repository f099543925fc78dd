#include "policy/train/batch_maker.h"

#include <algorithm>
#include <tuple>

#include "core/error.h"
#include "core/rng.h"
#include "policy/preprocess/camera_input.h"
#include "policy/text/prompt.h"
#include "policy/train/augment.h"

namespace foresight::train {

preprocess::NormStatsSet ComputeDemoNormStats(const DemoSource& source,
                                              const std::vector<int>& episodes) {
  std::vector<float> states, actions;
  for (int e : episodes) {
    const DemoEpisode& ep = source.episode(e);
    for (int t = 0; t < ep.length(); ++t) {
      for (double v : ep.proprio[t]) states.push_back(static_cast<float>(v));
      for (double v : ep.actions[t]) actions.push_back(static_cast<float>(v));
    }
  }
  preprocess::NormStatsSet set;
  set["state"] = preprocess::ComputeNormStats(states, kProprioDim);
  set["actions"] = preprocess::ComputeNormStats(actions, 7);
  return set;
}

std::vector<float> ActionToModel(const Action& a, const preprocess::NormStats& stats, int dims) {
  std::vector<float> x(a.begin(), a.end());
  return preprocess::PadTo(preprocess::Normalize(x, stats, preprocess::NormMode::kQuantile), dims);
}

std::vector<float> StateToModel(const Proprio& q, const preprocess::NormStats& stats, int dims) {
  std::vector<float> x(q.begin(), q.end());
  return preprocess::PadTo(preprocess::Normalize(x, stats, preprocess::NormMode::kQuantile), dims);
}

namespace {

std::vector<int> Lengths(const DemoSource& source) {
  std::vector<int> out;
  for (int i = 0; i < source.num_episodes(); ++i) out.push_back(source.episode(i).length());
  return out;
}

bool IsCorrection(TrainMode m) {
  return m == TrainMode::kCorrectionStage1 || m == TrainMode::kCorrectionStage2;
}

}  // namespace

BatchMaker::BatchMaker(const DemoSource& source, std::vector<int> episodes, const TrainConfig& cfg,
                       const pi05::Pi05Config& model, const preprocess::NormStatsSet& stats,
                       const text::TokenizerConfig& tokenizer, bool need_images)
    : source_(source),
      episodes_(std::move(episodes)),
      cfg_(cfg),
      model_(model),
      state_stats_(preprocess::GetStats(stats, "state")),
      action_stats_(preprocess::GetStats(stats, "actions")),
      sampler_(episodes_, Lengths(source)),
      need_images_(need_images) {
  FS_CHECK(model_.num_cameras >= 2, model.name, ": training needs 2 camera slots, config has ",
           model_.num_cameras);
  // The correction module learns the state that the committed actions lead to; in a noisy
  // demo the executed actions were not the recorded ones, so that target would be wrong.
  if (IsCorrection(cfg_.mode)) {
    for (int e : episodes_) {
      const auto& p = source_.episode(e).perturbed;
      FS_CHECK(std::find(p.begin(), p.end(), 1) == p.end(), cfg.source, ": episode ", e, " (",
               source_.episode(e).task,
               ") was recorded with action noise; correction training needs clean demos");
    }
  }
  auto tok = text::MakeTokenizer(tokenizer);
  text::PromptOptions opts = tokenizer.prompt;
  opts.max_len = model_.max_token_len;
  FS_CHECK(opts.format == text::PromptFormat::kPlain, cfg.source,
           ": only the plain prompt format is supported for training");
  for (int e : episodes_) {
    const std::string& ins = source_.episode(e).instruction;
    if (prompts_.count(ins)) continue;
    text::TokenizedPrompt p = text::TokenizePrompt(*tok, ins, {}, opts);
    for (int id : p.ids)
      FS_CHECK(id >= 0 && id < model_.vocab_size, "instruction '", ins, "': token id ", id,
               " outside the model's vocabulary of ", model_.vocab_size);
    prompts_[ins] = std::move(p);
  }
}

SampleAlignment BatchMaker::Draw(std::int64_t step, int i) const {
  Rng rng(SeedFor({cfg_.seed, static_cast<std::uint64_t>(step), static_cast<std::uint64_t>(i),
                   0xA11Cu}));
  const int H = model_.chunk_len;
  switch (cfg_.mode) {
    case TrainMode::kBc: {
      auto [e, t] = sampler_.DrawFrame(rng);
      SampleAlignment s = AlignBc(e, t, sampler_.length(e), H);
      MaskAfterPerturbation(source_.episode(e).perturbed, s);
      return s;
    }
    case TrainMode::kVlash: {
      auto [e, t] = sampler_.DrawFrame(rng);
      const int k = static_cast<int>(rng.Below(cfg_.max_offset + 1));
      SampleAlignment s = AlignVlash(e, t, k, sampler_.length(e), H);
      MaskAfterPerturbation(source_.episode(e).perturbed, s);
      return s;
    }
    case TrainMode::kCorrectionStage1:
    case TrainMode::kCorrectionStage2: {
      const int dmax = std::min(cfg_.delta_max, model_.correction.max_prefix_len);
      auto [e, t, d] = sampler_.DrawWithDelta(rng, dmax);
      SampleAlignment s = AlignCorrection(e, t, d, sampler_.length(e), H);
      // the expert's state input is the state its chunk starts at (stage 2's module keeps q_t)
      if (cfg_.future_state && cfg_.mode == TrainMode::kCorrectionStage1) s.state_t = t + d;
      return s;
    }
  }
  throw Error("unreachable");
}

void BatchMaker::Fill(const SampleAlignment& s, int slot, Rng& rng, Batch& b) const {
  const DemoEpisode& ep = source_.episode(s.episode);
  const int S = model_.vision.image_size_px, C = model_.num_cameras;
  const size_t img = 3ul * S * S;
  const bool augment = !IsCorrection(cfg_.mode);
  if (need_images_) {
    const ImageU8* cams[2] = {&ep.agentview[s.image_t], &ep.wrist[s.image_t]};
    for (int c = 0; c < 2; ++c) {
      auto chw = AugmentedCamera(*cams[c], S, cfg_.augment, augment, rng);
      std::copy(chw.begin(), chw.end(), b.images.begin() + (slot * C + c) * img);
      b.image_mask[slot * C + c] = 1;
    }
    // Extra slots (a config with more cameras) stay -1 with mask 0, as openpi's missing cameras.
    if (s.future_image_t >= 0) {
      const ImageU8* fut[2] = {&ep.agentview[s.future_image_t], &ep.wrist[s.future_image_t]};
      for (int c = 0; c < 2; ++c) {
        auto chw = AugmentedCamera(*fut[c], S, cfg_.augment, false, rng);
        std::copy(chw.begin(), chw.end(), b.future_images.begin() + (slot * C + c) * img);
      }
    }
  }
  const auto& prompt = prompts_.at(ep.instruction);
  const int L = model_.max_token_len;
  for (int j = 0; j < L; ++j) {
    b.tokens[slot * L + j] = prompt.ids[j];
    b.token_mask[slot * L + j] = prompt.mask[j];
  }
  const int P = model_.proprio_dim, A = model_.action_dim, H = model_.chunk_len;
  auto q = StateToModel(ep.proprio[s.state_t], state_stats_, P);
  std::copy(q.begin(), q.end(), b.state.begin() + slot * P);
  for (int i = 0; i < H; ++i) {
    auto a = ActionToModel(ep.actions[s.target_frames[i]], action_stats_, A);
    std::copy(a.begin(), a.end(), b.actions.begin() + (slot * H + i) * A);
    b.step_mask[slot * H + i] = s.step_valid[i];
  }
  if (IsCorrection(cfg_.mode)) {
    const int K = model_.correction.max_prefix_len;
    for (size_t i = 0; i < s.committed_frames.size() && static_cast<int>(i) < K; ++i) {
      auto a = ActionToModel(ep.actions[s.committed_frames[i]], action_stats_, A);
      std::copy(a.begin(), a.end(), b.committed.begin() + (slot * K + i) * A);
      b.committed_mask[slot * K + i] = 1;
    }
    b.delta[slot] = static_cast<float>(s.offset);
    auto q_t = StateToModel(ep.proprio[s.image_t], state_stats_, P);
    std::copy(q_t.begin(), q_t.end(), b.module_state.begin() + slot * P);
  }
}

void BatchMaker::FrameInputs(int episode, int t, float* images, std::uint8_t* image_mask,
                             std::int64_t* tokens, std::uint8_t* token_mask) const {
  const DemoEpisode& ep = source_.episode(episode);
  const int S = model_.vision.image_size_px, C = model_.num_cameras;
  const size_t img = 3ul * S * S;
  std::fill(images, images + C * img, -1.0f);
  std::fill(image_mask, image_mask + C, 0);
  const ImageU8* cams[2] = {&ep.agentview[t], &ep.wrist[t]};
  for (int c = 0; c < 2; ++c) {
    auto chw = preprocess::PrepareCamera(*cams[c], S).chw;
    std::copy(chw.begin(), chw.end(), images + c * img);
    image_mask[c] = 1;
  }
  const auto& prompt = prompts_.at(ep.instruction);
  for (int j = 0; j < model_.max_token_len; ++j) {
    tokens[j] = prompt.ids[j];
    token_mask[j] = prompt.mask[j];
  }
}

Batch BatchMaker::Make(std::int64_t step) const {
  const int B = cfg_.batch_size, C = model_.num_cameras, S = model_.vision.image_size_px;
  const int L = model_.max_token_len, P = model_.proprio_dim, A = model_.action_dim;
  const int H = model_.chunk_len, K = model_.correction.max_prefix_len;
  Batch b;
  b.step = step;
  b.size = B;
  const size_t img = 3ul * S * S;
  if (need_images_) {
    b.images.assign(B * C * img, -1.0f);
    b.image_mask.assign(B * C, 0);
    if (IsCorrection(cfg_.mode)) b.future_images.assign(B * C * img, -1.0f);
  }
  b.tokens.assign(B * L, 0);
  b.token_mask.assign(B * L, 0);
  b.state.assign(B * P, 0.0f);
  b.actions.assign(B * H * A, 0.0f);
  b.step_mask.assign(B * H, 0.0f);
  if (IsCorrection(cfg_.mode)) {
    b.committed.assign(B * K * A, 0.0f);
    b.committed_mask.assign(B * K, 0);
    b.delta.assign(B, 0.0f);
    b.module_state.assign(B * P, 0.0f);
  }
  for (int i = 0; i < B; ++i) {
    SampleAlignment s = Draw(step, i);
    Rng rng(SeedFor({cfg_.seed, static_cast<std::uint64_t>(step), static_cast<std::uint64_t>(i),
                     0xA06u}));
    Fill(s, i, rng, b);
    b.samples.push_back(std::move(s));
  }
  return b;
}

}  // namespace foresight::train
