// policy/train/optimizer.h: the flat AdamW against torch::optim::AdamW, and its state handling.
#include "policy/train/optimizer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"

namespace foresight::train {
namespace {

// A small MLP; the same seed gives the same weights.
torch::nn::Sequential Net(int seed) {
  torch::manual_seed(seed);
  return torch::nn::Sequential(torch::nn::Linear(6, 16), torch::nn::GELU(),
                               torch::nn::LayerNorm(torch::nn::LayerNormOptions({16})),
                               torch::nn::Linear(16, 3));
}

OptimConfig Cfg(bool flat) {
  OptimConfig c;
  c.lr = 1e-2;
  c.weight_decay = 0.1;  // large enough to show in a few steps
  c.grad_clip_norm = 0.5;
  c.flat = flat;
  return c;
}

std::vector<torch::Tensor> Params(torch::nn::Sequential& net) {
  std::vector<torch::Tensor> p = net->parameters();
  for (auto& t : p) t.set_requires_grad(true);
  return p;
}

// One training step on a fixed batch; returns the gradient norm before clipping.
double Step(torch::nn::Sequential& net, Optimizer& opt, int step, double lr) {
  torch::manual_seed(100 + step);
  const torch::Tensor x = torch::randn({8, 6}), y = torch::randn({8, 3});
  opt.ZeroGrad();
  torch::mse_loss(net->forward(x), y).backward();
  const double n = opt.ClipGradNorm(0.5).item<double>();
  opt.Step(lr);
  opt.UpdateEma(0.9);
  return n;
}

// What Save wrote, to load from.
std::stringstream Saved(const Optimizer& opt) {
  torch::serialize::OutputArchive o;
  opt.Save(o);
  std::stringstream out;
  o.save_to(out);
  return out;
}

double MaxDiff(torch::nn::Sequential& a, torch::nn::Sequential& b) {
  double m = 0;
  auto pa = a->parameters(), pb = b->parameters();
  for (size_t i = 0; i < pa.size(); ++i)
    m = std::max(m, (pa[i] - pb[i]).abs().max().item<double>());
  return m;
}

TEST(FlatAdamW, MatchesTorchAdamWWithClippingDecayAndEma) {
  auto a = Net(1), b = Net(1);
  auto flat = MakeOptimizer(Cfg(true), Params(a));
  auto ref = MakeOptimizer(Cfg(false), Params(b));
  bool clipped = false;
  for (int s = 0; s < 12; ++s) {
    const double lr = 1e-2 * (s + 1) / 12.0;
    const double na = Step(a, *flat, s, lr), nb = Step(b, *ref, s, lr);
    EXPECT_NEAR(na, nb, 1e-5 * nb) << "step " << s;
    clipped |= nb > 0.5;
  }
  EXPECT_TRUE(clipped) << "the fixture should exercise the clipping";
  EXPECT_LT(MaxDiff(a, b), 1e-5);
  auto fresh = Net(1);
  EXPECT_GT(MaxDiff(a, fresh), 1e-2) << "the weights should have moved";
  flat->SwapEma();
  ref->SwapEma();
  EXPECT_LT(MaxDiff(a, b), 1e-5) << "EMAs differ";
  flat->SwapEma();
  ref->SwapEma();
  EXPECT_LT(MaxDiff(a, b), 1e-5) << "a second swap should restore the weights";
}

TEST(FlatAdamW, SavedStateResumesBitwiseAfterModuleLoad) {
  auto a = Net(2);
  auto opt = MakeOptimizer(Cfg(true), Params(a));
  for (int s = 0; s < 3; ++s) Step(a, *opt, s, 1e-2);
  std::stringstream weights, state = Saved(*opt);
  {
    torch::serialize::OutputArchive m;
    a->save(m);
    m.save_to(weights);
  }
  for (int s = 3; s < 6; ++s) Step(a, *opt, s, 1e-2);

  auto b = Net(3);  // other weights, replaced by the load
  auto opt_b = MakeOptimizer(Cfg(true), Params(b));
  torch::serialize::InputArchive m, o;
  m.load_from(weights);
  b->load(m);  // gives the parameters new storage: Load re-attaches them
  o.load_from(state);
  opt_b->Load(o, "state.pt");
  for (int s = 3; s < 6; ++s) Step(b, *opt_b, s, 1e-2);
  EXPECT_EQ(MaxDiff(a, b), 0.0);
}

TEST(FlatAdamW, RefusesAStateOfTheOtherOptimizer) {
  auto a = Net(4), b = Net(4);
  auto flat = MakeOptimizer(Cfg(true), Params(a));
  auto ref = MakeOptimizer(Cfg(false), Params(b));
  std::stringstream flat_state = Saved(*flat), ref_state = Saved(*ref);
  torch::serialize::InputArchive x, y;
  x.load_from(flat_state);
  y.load_from(ref_state);
  try {
    flat->Load(y, "run/state/state.pt");
    FAIL() << "loaded a per-tensor state";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run/state/state.pt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("optim.flat: false"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ref->Load(x, "state.pt"), Error);
}

TEST(FlatAdamW, ATiedTensorGetsOneUpdate) {
  auto a = Net(5), b = Net(5);
  std::vector<torch::Tensor> twice = Params(a);
  twice.push_back(twice[0]);  // registered twice, as tied weights are
  auto flat = MakeOptimizer(Cfg(true), twice);
  auto ref = MakeOptimizer(Cfg(false), Params(b));
  for (int s = 0; s < 4; ++s) {
    Step(a, *flat, s, 1e-2);
    Step(b, *ref, s, 1e-2);
  }
  EXPECT_LT(MaxDiff(a, b), 1e-5);
}

TEST(FlatAdamW, RejectsParametersItCannotFlatten) {
  torch::Tensor d = torch::zeros({3}, torch::kFloat64).set_requires_grad(true);
  try {
    MakeOptimizer(Cfg(true), {d});
    FAIL() << "accepted a float64 parameter";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("float32"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MakeOptimizer(Cfg(true), {}), Error);
}

}  // namespace
}  // namespace foresight::train
