#include "policy/pi05/pi05_policy.h"

#include <tuple>
#include <utility>

#include "core/error.h"
#include "policy/pi05/flow_matching.h"

namespace foresight::pi05 {
namespace {

const Pi05PrefixState& AsPi05(const PrefixState& p) {
  const auto* s = dynamic_cast<const Pi05PrefixState*>(&p);
  FS_CHECK(s != nullptr, "prefix state was not made by a Pi05Policy");
  return *s;
}

torch::Tensor FromDoubles(const std::vector<double>& v) {
  return torch::tensor(v, torch::kDouble).to(torch::kFloat);
}

// Stacks batch-1 model inputs on the batch dimension.
PrefixInputs CatPrefixInputs(const std::vector<PrefixInputs>& rows) {
  std::vector<torch::Tensor> images, image_masks, ids, masks;
  for (const PrefixInputs& r : rows) {
    images.push_back(r.images);
    image_masks.push_back(r.image_masks);
    ids.push_back(r.tokens);
    masks.push_back(r.token_mask);
  }
  return {torch::cat(images, 0), torch::cat(image_masks, 0), torch::cat(ids, 0),
          torch::cat(masks, 0)};
}

PrefixCache CatCaches(const std::vector<const PrefixCache*>& rows) {
  PrefixCache out;
  const size_t layers = rows[0]->kv.size();
  for (size_t l = 0; l < layers; ++l) {
    std::vector<torch::Tensor> k, v;
    for (const PrefixCache* r : rows) {
      FS_CHECK(r->kv.size() == layers, "DenoiseBatch: prefixes of different models");
      k.push_back(r->kv[l].k);
      v.push_back(r->kv[l].v);
    }
    out.kv.push_back({torch::cat(k, 0), torch::cat(v, 0)});
  }
  std::vector<torch::Tensor> hidden, valid, num_valid;
  for (const PrefixCache* r : rows) {
    hidden.push_back(r->hidden);
    valid.push_back(r->valid);
    num_valid.push_back(r->num_valid);
  }
  out.hidden = torch::cat(hidden, 0);
  out.valid = torch::cat(valid, 0);
  out.num_valid = torch::cat(num_valid, 0);
  return out;
}

// Row b of a batched cache, as views (the batch's storage lives while any row does).
PrefixCache CacheRow(const PrefixCache& c, int64_t b) {
  PrefixCache out;
  for (const LayerKv& kv : c.kv) out.kv.push_back({kv.k.narrow(0, b, 1), kv.v.narrow(0, b, 1)});
  out.hidden = c.hidden.narrow(0, b, 1);
  out.valid = c.valid.narrow(0, b, 1);
  out.num_valid = c.num_valid.narrow(0, b, 1);
  return out;
}

}  // namespace

DeviceOptions ParseDeviceOptions(const std::string& device, const std::string& dtype,
                                 const std::string& where, const std::string& dtype_where) {
  DeviceOptions out;
  if (device == "cpu") {
    out.device = torch::kCPU;
  } else if (device == "cuda" || device.rfind("cuda:", 0) == 0) {
    FS_CHECK(torch::cuda::is_available(), where, ": device '", device,
             "' asked for, but CUDA is not available in this build/machine");
    int index = 0;
    if (device.size() > 5) {
      const std::string n = device.substr(5);
      FS_CHECK(!n.empty() && n.find_first_not_of("0123456789") == std::string::npos, where,
               ": bad device '", device, "' (expected cpu, cuda or cuda:N)");
      index = std::stoi(n);
    }
    FS_CHECK(index < static_cast<int>(torch::cuda::device_count()), where, ": device '", device,
             "' but only ", torch::cuda::device_count(), " CUDA device(s)");
    out.device = torch::Device(torch::kCUDA, static_cast<c10::DeviceIndex>(index));
  } else {
    throw Error(StrCat(where, ": bad device '", device, "' (expected cpu, cuda or cuda:N)"));
  }
  if (dtype == "float32" || dtype == "fp32") {
    out.dtype = torch::kFloat;
  } else if (dtype == "bfloat16" || dtype == "bf16") {
    out.dtype = torch::kBFloat16;
  } else {
    throw Error(StrCat(dtype_where.empty() ? where : dtype_where, ": bad dtype '", dtype,
                       "' (expected float32|fp32 or bfloat16|bf16)"));
  }
  return out;
}

Pi05Policy::Pi05Policy(Pi05Model model, correction::FutureCorrection correction,
                       InputProcessing processing, const DeviceOptions& dev)
    : model_(std::move(model)),
      correction_(std::move(correction)),
      processing_(std::move(processing)),
      dev_(dev) {
  FS_CHECK(processing_.image && processing_.tokenizer && processing_.normalizer,
           "Pi05Policy: input processing is incomplete");
  FS_CHECK(
      dev_.dtype == torch::kFloat || dev_.dtype == torch::kBFloat16 || dev_.dtype == torch::kDouble,
      "Pi05Policy: dtype must be float32, bfloat16 or float64");
  FS_CHECK(!dev_.device.is_cuda() || torch::cuda::is_available(),
           "Pi05Policy: CUDA device asked for, but CUDA is not available");
  model_->to(dev_.device, dev_.dtype);
  model_->eval();
  if (correction_) {
    correction_->to(dev_.device, dev_.dtype);
    correction_->eval();
  }
  if (dev_.engine.path == engine::EnginePath::kOptimized && !model_->config().state_conditioning) {
    engine_ = engine::MakeEngine(model_, dev_.engine);
  }
}

PolicyCapabilities Pi05Policy::capabilities() const {
  PolicyCapabilities c;
  c.chunk_len = model_->config().chunk_len;
  c.state_conditioning = model_->config().state_conditioning;
  c.future_correction = static_cast<bool>(correction_);
  c.guided_inpainting = true;
  if (c.future_correction) c.max_future_steps = model_->config().correction.max_prefix_len;
  return c;
}

PrefixInputs Pi05Policy::MakePrefixInputs(const Observation& obs, const std::string& prompt) const {
  const Pi05Config& cfg = model_->config();
  const int s = cfg.vision.image_size_px;
  const int n = cfg.num_cameras;
  torch::Tensor images = torch::zeros({1, n, 3, s, s}, torch::kFloat);
  torch::Tensor masks = torch::zeros({1, n}, torch::kBool);
  const ImageU8* slots[2] = {&obs.agentview, &obs.wrist};
  for (int i = 0; i < std::min(n, 2); ++i) {
    if (slots[i]->empty()) continue;
    std::vector<float> px = processing_.image->ToModel(*slots[i], s);
    images[0][i].copy_(torch::from_blob(px.data(), {3, s, s}, torch::kFloat));
    masks[0][i] = true;
  }
  TokenizedPrompt tok = processing_.tokenizer->Tokenize(prompt, cfg.max_token_len);
  FS_CHECK(
      static_cast<int>(tok.ids.size()) == cfg.max_token_len && tok.mask.size() == tok.ids.size(),
      "tokenizer returned ", tok.ids.size(), " ids, expected ", cfg.max_token_len);
  torch::Tensor ids = torch::tensor(tok.ids, torch::kLong).unsqueeze(0);
  FS_CHECK(ids.max().item<int64_t>() < cfg.vocab_size && ids.min().item<int64_t>() >= 0,
           "tokenizer produced ids outside [0, ", cfg.vocab_size, ")");
  torch::Tensor tmask = torch::zeros({1, cfg.max_token_len}, torch::kBool);
  for (int i = 0; i < cfg.max_token_len; ++i) tmask[0][i] = static_cast<bool>(tok.mask[i]);
  // Images stay fp32 here; the vision tower casts them to its weight dtype.
  return {images.to(dev_.device), masks.to(dev_.device), ids.to(dev_.device),
          tmask.to(dev_.device)};
}

std::unique_ptr<PrefixState> Pi05Policy::EncodePrefix(const Observation& obs,
                                                      const std::string& prompt) {
  return std::move(EncodePrefixBatch({&obs}, {prompt})[0]);
}

std::vector<std::unique_ptr<PrefixState>> Pi05Policy::EncodePrefixBatch(
    const std::vector<const Observation*>& obs, const std::vector<std::string>& prompts) {
  FS_CHECK(obs.size() == prompts.size(), "EncodePrefixBatch: ", obs.size(), " observations but ",
           prompts.size(), " prompts");
  std::vector<std::unique_ptr<PrefixState>> out;
  if (obs.empty()) return out;
  std::vector<PrefixInputs> rows;
  for (size_t i = 0; i < obs.size(); ++i) rows.push_back(MakePrefixInputs(*obs[i], prompts[i]));
  torch::InferenceMode guard;
  if (engine_) {
    // The engine's prefix lives in its static batch-1 buffers; schedulers hold prefixes across
    // calls, so each one is cloned out.
    for (const PrefixInputs& in : rows) {
      auto p = std::make_unique<Pi05PrefixState>();
      p->cache = engine::ClonePrefix(engine_->EncodePrefix(in));
      out.push_back(std::move(p));
    }
    return out;
  }
  const PrefixCache batch = rows.size() == 1 ? model_->EncodePrefix(rows[0])
                                             : model_->EncodePrefix(CatPrefixInputs(rows));
  for (size_t i = 0; i < rows.size(); ++i) {
    auto p = std::make_unique<Pi05PrefixState>();
    p->cache = rows.size() == 1 ? batch : CacheRow(batch, static_cast<int64_t>(i));
    out.push_back(std::move(p));
  }
  return out;
}

ActionChunk Pi05Policy::Denoise(const PrefixState& prefix, const DenoiseRequest& request) {
  return DenoiseGroup({&prefix}, {&request})[0];
}

std::vector<ActionChunk> Pi05Policy::DenoiseBatch(const std::vector<const PrefixState*>& prefixes,
                                                  const std::vector<DenoiseRequest>& requests) {
  FS_CHECK(prefixes.size() == requests.size(), "DenoiseBatch: ", prefixes.size(), " prefixes but ",
           requests.size(), " requests");
  // Rows can share one forward only when they carry the same inputs.
  auto kind = [](const DenoiseRequest& r) {
    return std::make_tuple(r.num_steps, r.future != nullptr, r.state != nullptr,
                           r.guidance != nullptr, r.guidance ? r.guidance->max_weight : 0.0);
  };
  std::vector<ActionChunk> out(requests.size());
  std::vector<bool> done(requests.size(), false);
  for (size_t i = 0; i < requests.size(); ++i) {
    if (done[i]) continue;
    std::vector<size_t> idx;
    for (size_t j = i; j < requests.size(); ++j) {
      if (!done[j] && kind(requests[j]) == kind(requests[i])) idx.push_back(j);
    }
    std::vector<const PrefixState*> p;
    std::vector<const DenoiseRequest*> r;
    for (size_t j : idx) {
      p.push_back(prefixes[j]);
      r.push_back(&requests[j]);
      done[j] = true;
    }
    std::vector<ActionChunk> got = DenoiseGroup(p, r);
    for (size_t k = 0; k < idx.size(); ++k) out[idx[k]] = std::move(got[k]);
  }
  return out;
}

std::vector<ActionChunk> Pi05Policy::DenoiseGroup(
    const std::vector<const PrefixState*>& prefixes,
    const std::vector<const DenoiseRequest*>& requests) {
  const Pi05Config& cfg = model_->config();
  const DenoiseRequest& first = *requests[0];
  const int64_t n = static_cast<int64_t>(requests.size());
  FS_CHECK(first.num_steps >= 1, "Denoise: num_steps must be >= 1, got ", first.num_steps);
  const bool plain = first.future == nullptr && first.state == nullptr && first.guidance == nullptr;
  if (engine_ && plain && n > 1) {
    std::vector<ActionChunk> out;
    for (size_t i = 0; i < requests.size(); ++i) {
      out.push_back(DenoiseGroup({prefixes[i]}, {requests[i]})[0]);
    }
    return out;
  }
  std::vector<const PrefixCache*> caches;
  for (const PrefixState* p : prefixes) caches.push_back(&AsPi05(*p).cache);
  PrefixCache merged;
  if (n > 1) merged = CatCaches(caches);
  const PrefixCache& cache = n > 1 ? merged : *caches[0];
  SuffixConditioning cond;
  if (first.future != nullptr) {
    std::vector<torch::Tensor> mu;
    for (const DenoiseRequest* r : requests) {
      const auto* f = dynamic_cast<const Pi05FutureTokens*>(r->future);
      FS_CHECK(f != nullptr, "future tokens were not made by a Pi05Policy");
      mu.push_back(f->mu);
    }
    cond.future = n > 1 ? torch::cat(mu, 0) : mu[0];
  }
  if (first.state != nullptr) {
    FS_CHECK(cfg.state_conditioning, "Denoise: state given but the model is not state-conditioned");
    std::vector<torch::Tensor> st;
    for (const DenoiseRequest* r : requests) {
      st.push_back(FromDoubles(processing_.normalizer->StateToModel(*r->state, cfg.proprio_dim))
                       .unsqueeze(0));
    }
    cond.state = torch::cat(st, 0).to(dev_.device);
  }
  // Drawn on the CPU from core/rng.h (fp32), so every device and dtype sees the same noise; the
  // Euler state stays fp32 (the expert casts x_t to its dtype).
  std::vector<torch::Tensor> noises;
  for (const DenoiseRequest* r : requests) {
    noises.push_back(SeededNormal(r->noise_seed, {1, cfg.chunk_len, cfg.action_dim}));
  }
  torch::Tensor noise = torch::cat(noises, 0).to(dev_.device);
  torch::Tensor actions;
  if (first.guidance != nullptr) {
    RtcGuidance rg;
    rg.max_weight = first.guidance->max_weight;
    rg.target = torch::zeros({n, cfg.chunk_len, cfg.action_dim}, torch::kFloat);
    rg.weights = torch::zeros({n, cfg.chunk_len, cfg.action_dim}, torch::kFloat);
    for (int64_t b = 0; b < n; ++b) {
      const InpaintGuidance& g = *requests[b]->guidance;
      FS_CHECK(
          g.weights.size() == g.target.size() && static_cast<int>(g.target.size()) <= cfg.chunk_len,
          "RTC guidance: target and weights must have equal length <= ", cfg.chunk_len);
      for (size_t i = 0; i < g.target.size(); ++i) {
        rg.target[b][i].copy_(
            FromDoubles(processing_.normalizer->ActionToModel(g.target[i], cfg.action_dim)));
        // Only the real action dims are guided; the padded dims carry no meaning.
        rg.weights[b][i].narrow(0, 0, kActionDim).fill_(g.weights[i]);
      }
    }
    rg.target = rg.target.to(dev_.device);
    rg.weights = rg.weights.to(dev_.device);
    torch::NoGradGuard no_grad;  // RtcGuidedVelocity re-enables grad for its VJP
    actions = model_->SampleActions(cache, noise, first.num_steps, cond, &rg);
  } else if (engine_ && plain) {
    torch::InferenceMode guard;
    actions = engine_->Expert(cache, noise, first.num_steps);
  } else {
    torch::InferenceMode guard;
    actions = model_->SampleActions(cache, noise, first.num_steps, cond, nullptr);
  }
  torch::Tensor all = actions.to(torch::kCPU, torch::kDouble).contiguous();
  std::vector<ActionChunk> out(requests.size());
  for (int64_t b = 0; b < n; ++b) {
    torch::Tensor a = all[b];
    out[b].resize(cfg.chunk_len);
    for (int i = 0; i < cfg.chunk_len; ++i) {
      out[b][i] = processing_.normalizer->ActionFromModel(a[i].data_ptr<double>());
    }
  }
  return out;
}

FuturePrediction Pi05Policy::PredictFuture(const PrefixState& prefix, const Proprio& proprio,
                                           const ActionChunk& committed) {
  return std::move(PredictFutureBatch({&prefix}, {proprio}, {committed})[0]);
}

std::vector<FuturePrediction> Pi05Policy::PredictFutureBatch(
    const std::vector<const PrefixState*>& prefixes, const std::vector<Proprio>& proprios,
    const std::vector<ActionChunk>& committed) {
  FS_CHECK(correction_, "PredictFuture: this policy has no correction module");
  FS_CHECK(prefixes.size() == proprios.size() && prefixes.size() == committed.size(),
           "PredictFutureBatch: ", prefixes.size(), " prefixes, ", proprios.size(), " proprios, ",
           committed.size(), " committed chunks");
  std::vector<FuturePrediction> preds;
  if (prefixes.empty()) return preds;
  const Pi05Config& cfg = model_->config();
  const int max_len = cfg.correction.max_prefix_len;
  const int64_t n = static_cast<int64_t>(prefixes.size());
  torch::Tensor actions = torch::zeros({n, max_len, cfg.action_dim}, torch::kFloat);
  torch::Tensor mask = torch::zeros({n, max_len}, torch::kBool);
  torch::Tensor delta = torch::zeros({n}, torch::kDouble);
  std::vector<torch::Tensor> states, hidden;
  for (int64_t b = 0; b < n; ++b) {
    const ActionChunk& c = committed[b];
    FS_CHECK(static_cast<int>(c.size()) <= max_len, "PredictFuture: ", c.size(),
             " committed actions exceed correction.max_prefix_len ", max_len);
    for (size_t i = 0; i < c.size(); ++i) {
      actions[b][i].copy_(FromDoubles(processing_.normalizer->ActionToModel(c[i], cfg.action_dim)));
      mask[b][i] = true;
    }
    delta[b] = static_cast<double>(c.size());
    states.push_back(FromDoubles(processing_.normalizer->StateToModel(proprios[b], cfg.proprio_dim))
                         .unsqueeze(0));
    hidden.push_back(AsPi05(*prefixes[b]).cache.hidden);
  }
  torch::InferenceMode guard;
  const torch::Tensor all_hidden = n > 1 ? torch::cat(hidden, 0) : hidden[0];
  correction::FutureOutput out =
      correction_->forward(all_hidden, torch::cat(states, 0).to(dev_.device),
                           actions.to(dev_.device), mask.to(dev_.device), delta.to(dev_.device));
  if (future_source_ == FutureSource::kCurrent) out.mu = out.current;
  out.mu = correction_->ExpertTokens(out.mu, delta);
  torch::Tensor conf = correction::Confidence(out.logvar).to(torch::kCPU, torch::kDouble);
  for (int64_t b = 0; b < n; ++b) {
    FuturePrediction pred;
    auto tokens = std::make_unique<Pi05FutureTokens>();
    tokens->mu = n > 1 ? out.mu.narrow(0, b, 1) : out.mu;
    pred.tokens = std::move(tokens);
    pred.confidence = conf[b].item<double>();
    preds.push_back(std::move(pred));
  }
  return preds;
}

std::unique_ptr<Pi05Policy> MakeRandomPi05Policy(const Pi05Config& cfg, std::uint64_t seed,
                                                 const DeviceOptions& dev) {
  Pi05Model model(cfg);
  model->InitParameters({seed, true});
  correction::FutureCorrection corr{nullptr};
  if (cfg.correction.enabled) {
    corr = correction::FutureCorrection(cfg.correction, cfg.vlm.width, cfg.expert.width,
                                        cfg.action_dim, cfg.proprio_dim);
    corr->InitParameters(SeedFor({seed, 1}), cfg.init_std, true);
  }
  return std::make_unique<Pi05Policy>(std::move(model), std::move(corr),
                                      SimpleInputProcessing(cfg.vocab_size), dev);
}

}  // namespace foresight::pi05
