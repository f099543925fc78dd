#include "policy/train/optimizer.h"

#include <cmath>
#include <set>
#include <utility>

#include "core/error.h"

namespace foresight::train {
namespace {

constexpr double kClipEps = 1e-6;  // clip_grad_norm_'s
// Slots start on 256-byte boundaries: GEMMs and vectorised kernels (CUDA's need 16-byte
// alignment to vectorise at all) read a parameter as fast as one allocated on its own. The
// padding stays zero: no gradient reaches it, so no update moves it.
constexpr std::int64_t kAlignFloats = 64;

class TorchAdamW final : public Optimizer {
 public:
  TorchAdamW(const OptimConfig& cfg, std::vector<torch::Tensor> params)
      : params_(std::move(params)) {
    torch::NoGradGuard ng;
    for (auto& p : params_) ema_.push_back(p.detach().clone());
    torch::optim::AdamWOptions o(cfg.lr);
    o.betas({cfg.beta1, cfg.beta2}).eps(cfg.eps).weight_decay(cfg.weight_decay);
    opt_ = std::make_unique<torch::optim::AdamW>(params_, o);
  }

  void ZeroGrad() override { opt_->zero_grad(); }

  torch::Tensor ClipGradNorm(double max_norm) override {
    const double n = torch::nn::utils::clip_grad_norm_(params_, max_norm > 0 ? max_norm : 1e30);
    return torch::tensor(n, torch::kFloat64);
  }

  void Step(double lr) override {
    for (auto& g : opt_->param_groups())
      static_cast<torch::optim::AdamWOptions&>(g.options()).lr(lr);
    opt_->step();
  }

  void UpdateEma(double decay) override {
    torch::NoGradGuard ng;
    for (size_t i = 0; i < params_.size(); ++i)
      ema_[i].mul_(decay).add_(params_[i].detach(), 1.0 - decay);
  }

  void SwapEma() override {
    torch::NoGradGuard ng;
    for (size_t i = 0; i < params_.size(); ++i) {
      torch::Tensor w = params_[i].detach().clone();
      params_[i].detach().copy_(ema_[i]);
      ema_[i].copy_(w);
    }
  }

  void Rebind() override {}

  void Save(torch::serialize::OutputArchive& ar) const override {
    torch::serialize::OutputArchive o;
    opt_->save(o);
    ar.write("optimizer", o);
    for (size_t i = 0; i < ema_.size(); ++i) ar.write("ema." + std::to_string(i), ema_[i]);
  }

  void Load(torch::serialize::InputArchive& ar, const std::string& path) override {
    torch::serialize::InputArchive o;
    FS_CHECK(ar.try_read("optimizer", o), path,
             ": this state was saved by the flat optimizer; resume with optim.flat: true");
    opt_->load(o);
    torch::NoGradGuard ng;
    for (size_t i = 0; i < ema_.size(); ++i) {
      torch::Tensor e;
      ar.read("ema." + std::to_string(i), e);
      FS_CHECK(e.sizes() == ema_[i].sizes(), path, ": EMA tensor ", i, " has the wrong shape");
      ema_[i].copy_(e);
    }
  }

 private:
  std::vector<torch::Tensor> params_;
  std::vector<torch::Tensor> ema_;
  std::unique_ptr<torch::optim::AdamW> opt_;
};

class FlatAdamW final : public Optimizer {
 public:
  FlatAdamW(const OptimConfig& cfg, std::vector<torch::Tensor> params) : cfg_(cfg) {
    // A tensor registered twice (tied weights) gets one slot.
    std::set<const void*> seen;
    for (auto& p : params)
      if (seen.insert(p.unsafeGetTensorImpl()).second) params_.push_back(p);
    FS_CHECK(!params_.empty(), "optimizer: no trainable parameters");
    const auto opts = params_[0].options();
    std::int64_t total = 0;
    for (const auto& p : params_) {
      FS_CHECK(p.scalar_type() == torch::kFloat32 && p.device() == params_[0].device(),
               "optimizer: optim.flat needs float32 parameters on one device, got ",
               p.scalar_type(), " on ", p.device().str());
      offsets_.push_back(total);
      total += (p.numel() + kAlignFloats - 1) / kAlignFloats * kAlignFloats;
    }
    torch::NoGradGuard ng;
    weights_ = torch::zeros({total}, opts);
    grads_ = torch::zeros({total}, opts);
    for (size_t i = 0; i < params_.size(); ++i) Attach(i);
    exp_avg_ = torch::zeros_like(weights_);
    exp_avg_sq_ = torch::zeros_like(weights_);
    ema_ = weights_.clone();
  }

  void ZeroGrad() override { grads_.zero_(); }

  torch::Tensor ClipGradNorm(double max_norm) override {
    // Autograd accumulates into a defined gradient in place; should it ever have replaced one,
    // its values are moved into the slot rather than lost.
    torch::NoGradGuard ng;
    for (size_t i = 0; i < params_.size(); ++i) {
      const torch::Tensor& g = params_[i].grad();
      if (g.defined() && g.data_ptr() == Slot(grads_, i).data_ptr()) continue;
      if (g.defined()) Slot(grads_, i).copy_(g.reshape(-1));
      params_[i].mutable_grad() = Slot(grads_, i).view(params_[i].sizes());
    }
    torch::Tensor norm = grads_.norm(2);
    if (max_norm > 0) grads_.mul_((max_norm / (norm + kClipEps)).clamp_max(1.0));
    return norm;
  }

  void Step(double lr) override {
    // torch::optim::AdamW's update, on the whole buffer.
    torch::NoGradGuard ng;
    ++step_;
    const double bc1 = 1.0 - std::pow(cfg_.beta1, static_cast<double>(step_));
    const double bc2 = 1.0 - std::pow(cfg_.beta2, static_cast<double>(step_));
    weights_.mul_(1.0 - lr * cfg_.weight_decay);
    exp_avg_.mul_(cfg_.beta1).add_(grads_, 1.0 - cfg_.beta1);
    exp_avg_sq_.mul_(cfg_.beta2).addcmul_(grads_, grads_, 1.0 - cfg_.beta2);
    const torch::Tensor denom = (exp_avg_sq_.sqrt() / std::sqrt(bc2)).add_(cfg_.eps);
    weights_.addcdiv_(exp_avg_, denom, -lr / bc1);
  }

  void UpdateEma(double decay) override {
    torch::NoGradGuard ng;
    ema_.mul_(decay).add_(weights_, 1.0 - decay);
  }

  void SwapEma() override {
    torch::NoGradGuard ng;
    torch::Tensor w = weights_.clone();
    weights_.copy_(ema_);
    ema_.copy_(w);
  }

  void Rebind() override {
    torch::NoGradGuard ng;
    for (size_t i = 0; i < params_.size(); ++i) {
      if (params_[i].data_ptr() == Slot(weights_, i).data_ptr()) continue;
      FS_CHECK(params_[i].device() == weights_.device(), "optimizer: parameter ", i, " moved to ",
               params_[i].device().str(), " away from ", weights_.device().str());
      Attach(i);
    }
  }

  void Save(torch::serialize::OutputArchive& ar) const override {
    torch::serialize::OutputArchive o;
    o.write("exp_avg", exp_avg_);
    o.write("exp_avg_sq", exp_avg_sq_);
    o.write("ema", ema_);
    o.write("step", torch::tensor(step_));
    ar.write("flat_adamw", o);
  }

  void Load(torch::serialize::InputArchive& ar, const std::string& path) override {
    Rebind();  // Module::load gave the parameters new storage
    torch::serialize::InputArchive o;
    FS_CHECK(ar.try_read("flat_adamw", o), path,
             ": this state was saved by the per-tensor optimizer; resume with optim.flat: false");
    torch::Tensor m, v, e, s;
    o.read("exp_avg", m);
    o.read("exp_avg_sq", v);
    o.read("ema", e);
    o.read("step", s);
    for (const torch::Tensor* t : {&m, &v, &e})
      FS_CHECK(t->sizes() == weights_.sizes(), path, ": optimizer state of ", t->numel(),
               " values for ", weights_.numel(), " trainable weights (another config?)");
    torch::NoGradGuard ng;
    exp_avg_.copy_(m);
    exp_avg_sq_.copy_(v);
    ema_.copy_(e);
    step_ = s.item<std::int64_t>();
  }

 private:
  torch::Tensor Slot(const torch::Tensor& buf, size_t i) const {
    return buf.narrow(0, offsets_[i], params_[i].numel());
  }

  // Makes parameter i a view of its slot, keeping its values.
  void Attach(size_t i) {
    torch::Tensor& p = params_[i];
    Slot(weights_, i).copy_(p.detach().reshape(-1));
    p.set_data(Slot(weights_, i).view(p.sizes()));
    p.mutable_grad() = Slot(grads_, i).view(p.sizes());
  }

  OptimConfig cfg_;
  std::vector<torch::Tensor> params_;
  std::vector<std::int64_t> offsets_;
  torch::Tensor weights_, grads_, exp_avg_, exp_avg_sq_, ema_;
  std::int64_t step_ = 0;
};

}  // namespace

std::unique_ptr<Optimizer> MakeOptimizer(const OptimConfig& cfg,
                                         std::vector<torch::Tensor> params) {
  if (cfg.flat) return std::make_unique<FlatAdamW>(cfg, std::move(params));
  return std::make_unique<TorchAdamW>(cfg, std::move(params));
}

}  // namespace foresight::train
