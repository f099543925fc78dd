#include "policy/weights/module_loader.h"

#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "policy/weights/torch_tensor.h"

namespace foresight::weights {
namespace {

struct Source {
  std::string key;  // as spelled in the file
  TensorRef ref;
};

bool AnyMatch(const std::vector<std::string>& patterns, const std::string& name) {
  return std::any_of(patterns.begin(), patterns.end(),
                     [&](const std::string& p) { return MatchesPattern(p, name); });
}

bool SameBytes(const TensorRef& a, const TensorRef& b) {
  return a.info->dtype == b.info->dtype && a.info->shape == b.info->shape &&
         std::memcmp(a.file->Data(*a.info), b.file->Data(*b.info), a.info->nbytes()) == 0;
}

// Resolves tied / unused language-model heads; edits `sources` in place.
void HandleHeads(const std::map<std::string, at::Tensor>& dest,
                 std::map<std::string, Source>& sources, const LoadOptions& options,
                 LoadReport& report) {
  const std::string embed = kEmbedTokensKey, head = kLmHeadKey, expert_head = kExpertLmHeadKey;
  const bool want_embed = dest.count(embed) > 0, want_head = dest.count(head) > 0;
  const bool has_embed = sources.count(embed) > 0, has_head = sources.count(head) > 0;
  if (want_embed && !has_embed && has_head) {
    sources[embed] = sources[head];
    report.notes.push_back(StrCat(embed, " taken from ", sources[head].key, " (tied weights)"));
    if (!want_head) sources.erase(head);
  }
  if (want_head && !has_head && has_embed) {
    sources[head] = sources[embed];
    report.notes.push_back(StrCat(head, " taken from ", sources[embed].key, " (tied weights)"));
  }
  if (!want_head && sources.count(head) > 0) {
    std::string how = "the module has no lm_head";
    if (has_embed && options.check_tied_lm_head) {
      how += SameBytes(sources[head].ref, sources[embed].ref)
                 ? "; it equals embed_tokens (tied)"
                 : "; WARNING: it differs from embed_tokens (untied checkpoint)";
    }
    report.notes.push_back(StrCat("ignored ", sources[head].key, ": ", how));
    sources.erase(head);
  }
  if (dest.count(expert_head) == 0 && sources.count(expert_head) > 0) {
    report.notes.push_back(StrCat("ignored ", sources[expert_head].key, ": unused by π0.5"));
    sources.erase(expert_head);
  }
}

}  // namespace

LoadReport LoadIntoModule(torch::nn::Module& module, const TensorMap& checkpoint, Layout layout,
                          const LoadOptions& options) {
  LoadReport report;
  report.checkpoint = checkpoint.Describe();
  report.layout = LayoutName(layout);

  std::map<std::string, at::Tensor> dest;
  for (const auto& item : module.named_parameters(/*recurse=*/true))
    dest[item.key()] = item.value();
  for (const auto& item : module.named_buffers(/*recurse=*/true)) dest[item.key()] = item.value();

  std::map<std::string, Source> sources;
  for (const std::string& key : checkpoint.Names()) {
    const std::string name = MapCheckpointKey(layout, key);
    auto [it, inserted] = sources.emplace(name, Source{key, checkpoint.Find(key)});
    FS_CHECK(inserted, report.checkpoint, ": keys '", it->second.key, "' and '", key,
             "' both map to '", name, "' under layout ", report.layout);
  }
  HandleHeads(dest, sources, options, report);

  std::int64_t ignored = 0;
  for (auto it = sources.begin(); it != sources.end();) {
    if (dest.count(it->first) == 0 && AnyMatch(options.ignore_unexpected, it->first)) {
      ++ignored;
      it = sources.erase(it);
    } else {
      ++it;
    }
  }
  if (ignored > 0) report.notes.push_back(StrCat("ignored ", ignored, " tensors by pattern"));

  std::vector<std::pair<const Source*, at::Tensor*>> plan;
  for (auto& [name, tensor] : dest) {
    auto it = sources.find(name);
    if (it == sources.end()) {
      if (AnyMatch(options.allow_missing, name)) {
        report.notes.push_back(StrCat("kept initial value of ", name, " (allowed missing)"));
      } else {
        report.missing.push_back(name);
      }
      continue;
    }
    const TensorInfo& info = *it->second.ref.info;
    if (info.shape != tensor.sizes().vec()) {
      report.wrong_shape.push_back(StrCat(name, ": checkpoint ", ShapeString(info.shape),
                                          " vs module ", ShapeString(tensor.sizes().vec())));
      continue;
    }
    plan.emplace_back(&it->second, &tensor);
  }
  for (const auto& [name, src] : sources) {
    if (dest.count(name) == 0) {
      report.unexpected.push_back(src.key == name ? name : StrCat(src.key, " (as ", name, ")"));
    }
  }
  const bool fail = !report.wrong_shape.empty() ||
                    (options.strict && (!report.missing.empty() || !report.unexpected.empty()));
  if (fail) {
    throw Error(StrCat("checkpoint does not match the module: ", report.missing.size(),
                       " missing, ", report.unexpected.size(), " unexpected, ",
                       report.wrong_shape.size(), " wrongly shaped\n",
                       report.Describe(options.max_listed)));
  }

  // File order keeps the reads sequential.
  std::sort(plan.begin(), plan.end(), [](const auto& a, const auto& b) {
    const TensorRef& x = a.first->ref;
    const TensorRef& y = b.first->ref;
    return x.file != y.file ? x.file->path() < y.file->path() : x.info->begin < y.info->begin;
  });
  for (auto& [src, tensor] : plan) {
    if (ToScalarType(src->ref.info->dtype) != tensor->scalar_type()) ++report.converted_tensors;
    CopyTensorInto(src->ref, *tensor);
    if (options.release_pages) src->ref.file->Release(*src->ref.info);
    ++report.loaded_tensors;
    report.loaded_elements += tensor->numel();
  }
  return report;
}

LoadReport LoadCheckpoint(torch::nn::Module& module, const std::string& path,
                          std::optional<Layout> layout, const LoadOptions& options) {
  const TensorMap map = TensorMap::Open(path);
  if (!layout) {
    auto it = map.metadata().find(kLayoutMetadataKey);
    layout = DetectLayout(map.Names(), it == map.metadata().end() ? "" : it->second);
  }
  return LoadIntoModule(module, map, *layout, options);
}

void SaveModule(const torch::nn::Module& module, const std::string& path,
                const std::map<std::string, std::string>& metadata, std::optional<DType> cast,
                const SaveFilter& keep) {
  std::vector<std::pair<std::string, at::Tensor>> tensors;
  auto add = [&](const std::string& name, const at::Tensor& value) {
    if (keep) {
      at::Tensor written = value.detach().to(torch::kCPU);
      if (cast && written.is_floating_point()) written = written.to(ToScalarType(*cast));
      if (!keep(name, written)) return;
    }
    tensors.emplace_back(name, value);
  };
  for (const auto& item : module.named_parameters(true)) add(item.key(), item.value());
  for (const auto& item : module.named_buffers(true)) add(item.key(), item.value());
  std::map<std::string, std::string> meta = metadata;
  meta["format"] = "pt";
  meta[kLayoutMetadataKey] = LayoutName(Layout::kForesight);
  WriteTorchSafetensors(path, tensors, meta, cast);
}

}  // namespace foresight::weights
