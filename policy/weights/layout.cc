#include "policy/weights/layout.h"

#include <utility>

#include "core/error.h"

namespace foresight::weights {
namespace {

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// Older transformers nested PaliGemma differently; openpi checkpoints exist in both spellings.
std::string CanonicalOpenpi(const std::string& key) {
  static const std::pair<const char*, const char*> kRenames[] = {
      {"paligemma_with_expert.paligemma.language_model.model.",
       "paligemma_with_expert.paligemma.model.language_model."},
      {"paligemma_with_expert.paligemma.language_model.lm_head.",
       "paligemma_with_expert.paligemma.lm_head."},
      {"paligemma_with_expert.paligemma.vision_tower.",
       "paligemma_with_expert.paligemma.model.vision_tower."},
      {"paligemma_with_expert.paligemma.multi_modal_projector.",
       "paligemma_with_expert.paligemma.model.multi_modal_projector."},
  };
  for (const auto& [from, to] : kRenames) {
    if (StartsWith(key, from)) return to + key.substr(std::string(from).size());
  }
  return key;
}

}  // namespace

const char* LayoutName(Layout layout) {
  switch (layout) {
    case Layout::kForesight:
      return "foresight";
    case Layout::kOpenpi:
      return "openpi";
    case Layout::kLerobot:
      return "lerobot";
  }
  return "?";
}

Layout ParseLayout(const std::string& name) {
  for (Layout l : {Layout::kForesight, Layout::kOpenpi, Layout::kLerobot}) {
    if (name == LayoutName(l)) return l;
  }
  throw Error(
      StrCat("unknown checkpoint layout '", name, "' (expected foresight, openpi or lerobot)"));
}

Layout DetectLayout(const std::vector<std::string>& keys, const std::string& layout_metadata) {
  if (!layout_metadata.empty()) return ParseLayout(layout_metadata);
  // LeRobot files may carry extra top-level tensors (normaliser buffers), so one π0.5 key
  // under "model." decides.
  for (const std::string& k : keys) {
    if (StartsWith(k, "model.paligemma_with_expert.") || StartsWith(k, "model.action_in_proj.")) {
      return Layout::kLerobot;
    }
  }
  return Layout::kOpenpi;
}

bool MatchesPattern(const std::string& pattern, const std::string& name) {
  // Iterative wildcard match with backtracking to the last '*'.
  size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (p < pattern.size() && pattern[p] == name[n]) {
      ++p;
      ++n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::string MapCheckpointKey(Layout layout, const std::string& key) {
  switch (layout) {
    case Layout::kForesight:
      return key;
    case Layout::kOpenpi:
      return CanonicalOpenpi(key);
    case Layout::kLerobot: {
      std::string k = StartsWith(key, "model.") ? key.substr(6) : key;
      if (StartsWith(k, "action_time_mlp_")) k = "time_mlp_" + k.substr(16);
      return CanonicalOpenpi(k);
    }
  }
  return key;
}

}  // namespace foresight::weights
