// libtorch training tests on the tiny config and the synthetic fixture (CPU, fp32).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/paths.h"
#include "policy/correction/correction.h"
#include "policy/pi05/pi05_model.h"
#include "policy/train/checkpoint.h"
#include "policy/train/eval_correction.h"
#include "policy/train/torch_helpers.h"
#include "policy/train/trainer.h"
#include "policy/weights/tensor_map.h"
#include "tests/train/fixture.h"
#include "tests/train/train_run_fixture.h"

namespace foresight::train {
namespace {

namespace fs = std::filesystem;
using testing::ReadBytes;

using TrainTest = testing::TrainRunTest;

TEST_F(TrainTest, LossDecreasesOnTinyFixture) {
  TrainConfig cfg = Config({"steps=80", "log_every=10", "checkpoint_every=1000"});
  RunSummary s = Train(cfg, *source_, Opts("bc"));
  EXPECT_TRUE(s.finished);
  EXPECT_LT(s.last_loss, 0.7 * s.first_loss) << s.first_loss << " -> " << s.last_loss;
  EXPECT_TRUE(fs::exists(dir_ / "bc/checkpoint/model.safetensors"));
  EXPECT_TRUE(fs::exists(dir_ / "bc/log.csv"));
}

TEST_F(TrainTest, ResumeEqualsUninterruptedBitwise) {
  TrainConfig cfg = Config({"steps=16", "checkpoint_every=4"});
  Train(cfg, *source_, Opts("full"));
  RunOptions first = Opts("split");
  first.stop_at_step = 7;
  RunSummary a = Train(cfg, *source_, first);
  EXPECT_FALSE(a.finished);
  EXPECT_EQ(a.end_step, 7);
  // An interrupt (the CLI's SIGINT flag) stops before the next step and saves the same state.
  std::atomic<bool> interrupt{true};
  RunOptions stopped = Opts("split");
  stopped.resume = true;
  stopped.interrupt = &interrupt;
  RunSummary i = Train(cfg, *source_, stopped);
  EXPECT_TRUE(i.interrupted);
  EXPECT_FALSE(i.finished);
  EXPECT_EQ(i.start_step, 7);
  EXPECT_EQ(i.end_step, 7);
  RunOptions second = Opts("split");
  second.resume = true;
  RunSummary b = Train(cfg, *source_, second);
  EXPECT_EQ(b.start_step, 7);
  EXPECT_TRUE(b.finished);
  const std::string x = ReadBytes((dir_ / "full/checkpoint/model.safetensors").string());
  const std::string y = ReadBytes((dir_ / "split/checkpoint/model.safetensors").string());
  ASSERT_FALSE(x.empty());
  EXPECT_TRUE(x == y) << "resumed export differs from the uninterrupted one";
  // Training state (raw weights + Adam moments) is identical too.
  CheckpointInfo info = ReadCheckpointInfo((dir_ / "full/checkpoint").string());
  EXPECT_EQ(info.metadata.at("foresight.steps"), "16");
  EXPECT_EQ(info.metadata.at("foresight.data_hash"), source_->Fingerprint());
}

// ResumeEqualsUninterruptedBitwise runs the default flat optimizer (Module::load gives the
// parameters new storage, which it must re-attach); the per-tensor one resumes so too.
TEST_F(TrainTest, PerTensorOptimizerResumesBitwise) {
  ExpectResumeEqualsUninterrupted(Config({"steps=8", "checkpoint_every=3", "optim.flat=false"}), 5);
}

TEST_F(TrainTest, FlatAndPerTensorOptimizersTrainTheSameModel) {
  // The exported (EMA) weights and the logged losses agree up to float rounding, and a state
  // saved by one optimizer is refused by the other with a message saying which to use.
  const std::vector<std::string> base = {"steps=8", "log_every=2", "checkpoint_every=1000"};
  auto with = [&](const std::string& flat) {
    std::vector<std::string> s = base;
    s.push_back("optim.flat=" + flat);
    return Config(s);
  };
  RunSummary f = Train(with("true"), *source_, Opts("flat"));
  RunSummary t = Train(with("false"), *source_, Opts("torch"));
  EXPECT_NEAR(f.last_loss, t.last_loss, 1e-4 * t.last_loss);
  const auto [mf, cf] = testing::LoadModelAndCorrection((dir_ / "flat/checkpoint").string());
  const auto [mt, ct] = testing::LoadModelAndCorrection((dir_ / "torch/checkpoint").string());
  const auto pf = mf->named_parameters(), pt = mt->named_parameters();
  ASSERT_EQ(pf.size(), pt.size());
  double max_diff = 0;
  for (const auto& kv : pf)
    max_diff = std::max(max_diff, (kv.value() - pt[kv.key()]).abs().max().item<double>());
  EXPECT_LT(max_diff, 1e-5);

  RunOptions stop = Opts("switch");
  stop.stop_at_step = 3;
  Train(with("true"), *source_, stop);
  RunOptions resume = Opts("switch");
  resume.resume = true;
  try {
    Train(with("false"), *source_, resume);
    FAIL() << "resumed a flat optimizer's state with the per-tensor one";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("state.pt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("optim.flat: true"), std::string::npos) << e.what();
  }
}

TEST_F(TrainTest, FitScheduleShortensTheStepsToTheBudgetAndKeepsThemOnResume) {
  // Far more steps than fit in 3 s: the fit (timed over warm-up steps 10-29) cuts them.
  TrainConfig cfg = Config({"steps=1000000", "optim.warmup_steps=30", "checkpoint_every=1000"});
  RunOptions no_budget = Opts("fit_no_budget");
  no_budget.fit_schedule = true;
  EXPECT_THROW(Train(cfg, *source_, no_budget), Error);

  RunOptions first = Opts("fit");
  first.fit_schedule = true;
  first.max_minutes = 0.05;
  first.stop_at_step = 35;  // just after the fit
  RunSummary a = Train(cfg, *source_, first);
  EXPECT_FALSE(a.finished);
  EXPECT_EQ(a.end_step, 35);
  EXPECT_GT(a.planned_steps, 30);
  EXPECT_LT(a.planned_steps, 1000000);
  // A resume keeps the fitted count even without a budget, and ends the schedule there.
  RunOptions second = Opts("fit");
  second.resume = true;
  second.fit_schedule = true;
  second.stop_at_step = 36;
  RunSummary b = Train(cfg, *source_, second);
  EXPECT_EQ(b.start_step, 35);
  EXPECT_EQ(b.planned_steps, a.planned_steps);
  // The learning rate of a logged step follows the fitted schedule.
  std::ifstream log(dir_ / "fit/log.csv");
  std::string line, last;
  while (std::getline(log, line)) last = line;
  std::stringstream row(last);
  std::string step_s, loss_s, lr_s;
  std::getline(row, step_s, ',');
  std::getline(row, loss_s, ',');
  std::getline(row, lr_s, ',');
  EXPECT_NEAR(std::stod(lr_s), LearningRate(cfg.optim, std::stoll(step_s) - 1, a.planned_steps),
              1e-9);
}

TEST_F(TrainTest, LoaderRejectsACheckpointOfAnotherConfig) {
  TrainConfig cfg = Config({"steps=2"});
  Train(cfg, *source_, Opts("bc"));
  CheckpointInfo info = ReadCheckpointInfo((dir_ / "bc/checkpoint").string());
  pi05::Pi05Config other = info.model_config;
  other.expert.depth = 3;
  other.vlm.depth = 3;
  pi05::Pi05Model model(other);
  try {
    LoadCheckpointWeights(info, other, *model, nullptr);
    FAIL() << "expected a config mismatch error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("differs from the requested config"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expert.depth: 2 != 3"), std::string::npos) << msg;
  }
  // The matching config loads, and the loaded policy runs.
  auto policy = LoadTrainedPolicy((dir_ / "bc/checkpoint").string());
  EXPECT_NE(policy, nullptr);
}

TEST_F(TrainTest, VlashTrainsAStateConditionedModel) {
  TrainConfig cfg = Config({"mode=vlash", "steps=4"});
  RunSummary s = Train(cfg, *source_, Opts("vlash"));
  EXPECT_TRUE(s.finished);
  CheckpointInfo info = ReadCheckpointInfo((dir_ / "vlash/checkpoint").string());
  EXPECT_TRUE(info.model_config.state_conditioning);
}

TEST_F(TrainTest, CorrectionFromReducedTokensMatchesForward) {
  pi05::Pi05Config cfg = pi05::LoadPi05Config(RepoPath("configs/model/tiny.yaml"));
  correction::FutureCorrection m(cfg.correction, cfg.vlm.width, cfg.expert.width, cfg.action_dim,
                                 cfg.proprio_dim);
  m->InitParameters(3, 0.02, false);
  torch::manual_seed(0);
  auto h = torch::randn({2, 12, cfg.vlm.width});
  auto q = torch::randn({2, cfg.proprio_dim});
  auto a = torch::randn({2, cfg.correction.max_prefix_len, cfg.action_dim});
  auto mask = torch::ones({2, cfg.correction.max_prefix_len}, torch::kBool);
  auto d = torch::tensor({2.0f, 5.0f});
  torch::NoGradGuard ng;
  auto ref = m->forward(h, q, a, mask, d);
  auto c_t = m->token_reducer->forward(h);
  auto got = m->FromReduced(c_t, q, a, mask, d);
  EXPECT_TRUE(torch::equal(ref.mu, got.mu));
  EXPECT_TRUE(torch::equal(ref.logvar, got.logvar));
  EXPECT_TRUE(torch::equal(ref.current, c_t));
  EXPECT_FALSE(torch::equal(ref.mu, ref.current));  // the head does change the tokens
}

TEST_F(TrainTest, CorrectionStagesTrainAndEvaluate) {
  TrainConfig bc = Config({"steps=4"});
  Train(bc, *source_, Opts("bc"));
  const std::string bc_dir = (dir_ / "bc/checkpoint").string();
  TrainConfig s1 = Config({"mode=correction1", "steps=4", "init_from=" + bc_dir, "log_every=2"});
  RunSummary r1 = Train(s1, *source_, Opts("s1"));
  EXPECT_TRUE(r1.finished);
  // The aux column (stale-token loss minus true loss) is logged at the logged steps. On this
  // tiny BC-initialised model the future tokens barely move the loss (below fp32 resolution
  // here), which is what the column is there to show on real runs.
  EXPECT_TRUE(std::isfinite(r1.last_aux));
  EXPECT_LT(std::abs(r1.last_aux), 0.1 * r1.last_loss);
  const std::string s1_dir = (dir_ / "s1/checkpoint").string();
  ASSERT_TRUE(fs::exists(s1_dir + "/correction.safetensors"));
  TrainConfig s2 = Config(
      {"mode=correction2", "steps=30", "init_from=" + s1_dir, "optim.lr=1e-2", "log_every=5"});
  RunSummary r2 = Train(s2, *source_, Opts("s2"));
  EXPECT_TRUE(r2.finished);
  EXPECT_LT(r2.last_loss, r2.first_loss);
  CorrectionEvalOptions eo;
  eo.checkpoint = (dir_ / "s2/checkpoint").string();
  eo.delta_max = 4;
  eo.device = "cpu";
  auto rows = EvalCorrection(s2, *source_, eo);
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& r : rows) {
    EXPECT_GT(r.samples, 0);
    EXPECT_TRUE(std::isfinite(r.pred_error));
    EXPECT_GT(r.trivial_error, 0);
  }
  EXPECT_NE(CorrectionEvalMarkdown(rows, eo, "test").find("| all |"), std::string::npos);

  // Stage 2 may turn the stage-1 head residual: it starts at "no change" (mean_head zeroed),
  // below the untrained direct head on the same first batch. Exported against the stage-1
  // checkpoint (whose head is direct), the delta still loads: a base is compared on model
  // weights only.
  TrainConfig r = Config({"mode=correction2", "steps=30", "init_from=" + s1_dir, "optim.lr=1e-2",
                          "log_every=5", "correction.residual_mean=true", "export_base=" + s1_dir});
  RunSummary rr = Train(r, *source_, Opts("s2r"));
  EXPECT_TRUE(rr.finished);
  EXPECT_LT(rr.first_loss, r2.first_loss);
  const std::string r_dir = (dir_ / "s2r/checkpoint").string();
  EXPECT_TRUE(ReadCheckpointInfo(r_dir).model_config.correction.residual_mean);
  EXPECT_NE(LoadTrainedPolicy(r_dir), nullptr);
  eo.checkpoint = r_dir;
  EXPECT_EQ(EvalCorrection(r, *source_, eo).size(), 5u);
  // Continuing a residual head as a direct one would misread mean_head: refused.
  try {
    Train(Config({"mode=correction2", "steps=2", "init_from=" + r_dir}), *source_, Opts("s2d"));
    FAIL() << "a residual head was continued as a direct one";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("correction.residual_mean: true"), std::string::npos)
        << e.what();
  }
}

// The delta export against export_base comes after all the training: a base that is not there
// fails the run before it loads data or trains a step.
TEST_F(TrainTest, AMissingExportBaseFailsBeforeTraining) {
  Train(Config({"steps=2"}), *source_, Opts("bc"));
  const std::string bc_dir = (dir_ / "bc/checkpoint").string();
  const std::string moved = (dir_ / "moved").string();
  try {
    Train(Config({"mode=correction1", "steps=2", "init_from=" + bc_dir, "export_base=" + moved}),
          *source_, Opts("s1"));
    FAIL() << "a run with a missing export_base trained";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("export_base '" + moved + "'"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir_ / "s1/log.csv"));
}

TEST_F(TrainTest, ResidualMeanIsAStage2Option) {
  try {
    Config({"correction.residual_mean=true"});
    FAIL() << "residual_mean accepted for mode bc";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("correction2 only"), std::string::npos) << e.what();
  }
}

// correction.delta_tokens continues a stage-1 checkpoint that has no delta table: the table
// starts at zero and is trained with the expert; with train_reducer false the reducer (so the
// stage-2 module's targets) stays bit for bit; stage 2 keeps the table as it found it.
TEST_F(TrainTest, DeltaTokensContinueStage1AndSurviveStage2) {
  Train(Config({"steps=4"}), *source_, Opts("bc"));
  const std::string bc_dir = (dir_ / "bc/checkpoint").string();
  Train(Config({"mode=correction1", "steps=4", "init_from=" + bc_dir}), *source_, Opts("s1"));
  const std::string s1_dir = (dir_ / "s1/checkpoint").string();
  EXPECT_FALSE(ReadCheckpointInfo(s1_dir).model_config.correction.delta_tokens);
  RunSummary r =
      Train(Config({"mode=correction1", "steps=6", "init_from=" + s1_dir, "optim.lr=1e-2",
                    "correction.delta_tokens=true", "correction.train_reducer=false"}),
            *source_, Opts("s1d"));
  EXPECT_TRUE(r.finished);
  const std::string d_dir = (dir_ / "s1d/checkpoint").string();
  EXPECT_TRUE(ReadCheckpointInfo(d_dir).model_config.correction.delta_tokens);
  auto corr_params = [](const std::string& dir) {
    auto corr = testing::LoadModelAndCorrection(dir).second;
    std::map<std::string, torch::Tensor> out;
    for (auto& p : corr->named_parameters()) out[p.key()] = p.value().detach().clone();
    return out;
  };
  auto before = corr_params(s1_dir), after = corr_params(d_dir);
  for (const auto& [name, value] : before) {
    if (name.rfind("token_reducer.", 0) == 0) {
      EXPECT_TRUE(value.equal(after.at(name))) << name;
    }
  }
  ASSERT_EQ(after.count("delta_embed.weight"), 1u);
  EXPECT_GT(after.at("delta_embed.weight").abs().max().item<double>(), 0.0);
  EXPECT_NE(LoadTrainedPolicy(d_dir), nullptr);

  Train(Config({"mode=correction2", "steps=4", "init_from=" + d_dir}), *source_, Opts("s2"));
  auto s2 = corr_params((dir_ / "s2/checkpoint").string());
  EXPECT_TRUE(s2.at("delta_embed.weight").equal(after.at("delta_embed.weight")));
  try {
    Config({"correction.delta_tokens=true"});
    FAIL() << "delta_tokens accepted for mode bc";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("correction1 only"), std::string::npos) << e.what();
  }
}

// correction.future_state on a base without state conditioning: stage 1 adds a state MLP whose
// output starts at zero (the expert starts as the base's), trains it, and exports a delta
// checkpoint that holds it; the policy takes a state and future tokens; stage 2 keeps the MLP.
TEST_F(TrainTest, FutureStateAddsAStateInputToTheForesightExpert) {
  Train(Config({"steps=4"}), *source_, Opts("bc"));
  const std::string bc_dir = (dir_ / "bc/checkpoint").string();
  ASSERT_FALSE(ReadCheckpointInfo(bc_dir).model_config.state_conditioning);
  RunSummary r =
      Train(Config({"mode=correction1", "steps=6", "init_from=" + bc_dir, "export_base=" + bc_dir,
                    "optim.lr=1e-2", "correction.future_state=true"}),
            *source_, Opts("s1"));
  EXPECT_TRUE(r.finished);
  const std::string s1_dir = (dir_ / "s1/checkpoint").string();
  const CheckpointInfo info = ReadCheckpointInfo(s1_dir);
  EXPECT_TRUE(info.model_config.state_conditioning);
  ASSERT_TRUE(fs::exists(s1_dir + "/base.txt"));
  const weights::TensorMap delta = weights::TensorMap::Open(s1_dir + "/model.safetensors");
  EXPECT_TRUE(delta.Contains("state_mlp_in.weight"));
  EXPECT_TRUE(delta.Contains("state_mlp_out.weight"));
  auto m = testing::LoadModelAndCorrection(s1_dir).first;
  EXPECT_GT(m->state_mlp_out->weight.abs().max().item<double>(), 0.0);  // trained from zero
  auto policy = LoadTrainedPolicy(s1_dir);
  ASSERT_NE(policy, nullptr);
  EXPECT_TRUE(policy->capabilities().state_conditioning);
  EXPECT_TRUE(policy->capabilities().future_correction);

  Train(Config({"mode=correction2", "steps=4", "init_from=" + s1_dir}), *source_, Opts("s2"));
  auto m2 = testing::LoadModelAndCorrection((dir_ / "s2/checkpoint").string()).first;
  EXPECT_TRUE(m2->state_mlp_out->weight.equal(m->state_mlp_out->weight));
  try {
    Config({"mode=correction2", "correction.future_state=true"});
    FAIL() << "future_state accepted for stage 2";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("correction1 only"), std::string::npos) << e.what();
  }
}

// correction.predicted_future: stage 1 feeds the expert init_from's correction-module
// prediction in place of the true future tokens. It changes what the expert is trained on
// (same seed, same batches, another loss), leaves the module as it found it, and is refused
// where the module would be untrained or its reducer moved.
TEST_F(TrainTest, PredictedFutureTrainsTheExpertOnTheModulesPrediction) {
  Train(Config({"steps=4"}), *source_, Opts("bc"));
  const std::string bc_dir = (dir_ / "bc/checkpoint").string();
  Train(Config({"mode=correction1", "steps=4", "init_from=" + bc_dir}), *source_, Opts("s1"));
  const std::string s1_dir = (dir_ / "s1/checkpoint").string();
  Train(Config({"mode=correction2", "steps=6", "optim.lr=1e-2", "init_from=" + s1_dir}), *source_,
        Opts("s2"));
  const std::string s2_dir = (dir_ / "s2/checkpoint").string();
  auto stage1 = [&](const std::string& fraction, const std::string& name) {
    return Train(
        Config({"mode=correction1", "steps=3", "log_every=1", "init_from=" + s2_dir,
                "correction.train_reducer=false", "correction.predicted_future=" + fraction}),
        *source_, Opts(name));
  };
  const RunSummary truth = stage1("0", "truth"), pred = stage1("1", "pred"),
                   pred_again = stage1("1", "pred_again");
  EXPECT_TRUE(pred.finished);
  EXPECT_NE(truth.first_loss, pred.first_loss);
  EXPECT_EQ(pred.first_loss, pred_again.first_loss);  // the pick is seeded
  EXPECT_EQ(pred.last_loss, pred_again.last_loss);
  auto [m0, c0] = testing::LoadModelAndCorrection(s2_dir);
  auto [m1, c1] = testing::LoadModelAndCorrection((dir_ / "pred/checkpoint").string());
  for (const auto& kv : c0->named_parameters())
    EXPECT_TRUE(kv.value().equal(c1->named_parameters()[kv.key()])) << kv.key();
  EXPECT_FALSE(m0->action_out_proj->weight.equal(m1->action_out_proj->weight));

  auto refused = [&](std::vector<std::string> overrides, const std::string& want) {
    try {
      Train(Config(overrides), *source_, Opts("refused"));
      ADD_FAILURE() << "accepted: " << overrides.back();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("predicted_future"), std::string::npos) << e.what();
    }
  };
  refused({"mode=correction1", "init_from=" + s2_dir, "correction.predicted_future=0.5"},
          "train_reducer: false");
  refused({"mode=correction1", "init_from=" + bc_dir, "correction.train_reducer=false",
           "correction.predicted_future=0.5"},
          "needs a trained correction module");
  refused({"mode=correction1", "init_from=" + s2_dir, "correction.train_reducer=false",
           "correction.predicted_future=1.5"},
          "must be in [0, 1]");
  refused({"mode=correction2", "init_from=" + s2_dir, "correction.predicted_future=0.5"},
          "correction1 only");
}

// A delta checkpoint (only tensors that differ from its base) loads bit for bit like the
// self-contained export of the same run, is smaller, and refuses a missing or different base.
TEST_F(TrainTest, DeltaCheckpointLoadsLikeFullExport) {
  Train(Config({"steps=4"}), *source_, Opts("bc"));
  const std::string bc_dir = (dir_ / "bc/checkpoint").string();
  Train(Config({"mode=correction1", "steps=4", "init_from=" + bc_dir}), *source_, Opts("full"));
  Train(Config({"mode=correction1", "steps=4", "init_from=" + bc_dir, "export_base=" + bc_dir}),
        *source_, Opts("delta"));
  const std::string full_dir = (dir_ / "full/checkpoint").string();
  const std::string delta_dir = (dir_ / "delta/checkpoint").string();
  ASSERT_TRUE(fs::exists(delta_dir + "/base.txt"));
  EXPECT_LT(fs::file_size(delta_dir + "/model.safetensors"),
            fs::file_size(full_dir + "/model.safetensors") / 2);
  auto load = [](const std::string& dir) {
    CheckpointInfo info = ReadCheckpointInfo(dir);
    pi05::Pi05Model m(info.model_config);
    LoadCheckpointWeights(info, info.model_config, *m, nullptr);
    return m;
  };
  pi05::Pi05Model a = load(full_dir), b = load(delta_dir);
  auto pa = a->named_parameters(true), pb = b->named_parameters(true);
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& item : pa) {
    EXPECT_TRUE(torch::equal(item.value(), pb[item.key()])) << item.key();
  }
  // A different base (here the full export) has another hash: refused, naming the key.
  {
    std::ofstream(delta_dir + "/base.txt") << "../../full/checkpoint\n";
    try {
      load(delta_dir);
      FAIL() << "loaded against the wrong base";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("foresight.base_model_fnv"), std::string::npos)
          << e.what();
    }
  }
  fs::remove(delta_dir + "/base.txt");
  try {
    load(delta_dir);
    FAIL() << "loaded without base.txt";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("base.txt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace foresight::train
