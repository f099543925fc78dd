#include "policy/text/prompt.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/error.h"

namespace foresight::text {

PromptFormat ParsePromptFormat(const std::string& name) {
  if (name == "plain") return PromptFormat::kPlain;
  if (name == "discrete_state") return PromptFormat::kDiscreteState;
  throw Error(StrCat("unknown prompt format '", name, "' (expected plain or discrete_state)"));
}

const char* PromptFormatName(PromptFormat format) {
  return format == PromptFormat::kPlain ? "plain" : "discrete_state";
}

std::string CleanTaskText(const std::string& task, bool lower_case) {
  const size_t b = task.find_first_not_of(" \t\n\r\f\v");
  if (b == std::string::npos) return "";
  const size_t e = task.find_last_not_of(" \t\n\r\f\v");
  std::string s = task.substr(b, e - b + 1);
  for (char& c : s) {
    if (c == '_' || c == '\n') c = ' ';
    if (lower_case) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

std::vector<int> DiscretizeState(const std::vector<float>& normalized_state) {
  std::vector<int> bins;
  bins.reserve(normalized_state.size());
  for (size_t i = 0; i < normalized_state.size(); ++i) {
    const double x = normalized_state[i];
    FS_CHECK(std::isfinite(x), "state[", i, "] = ", x, " is not finite");
    // np.digitize(x, edges) - 1 with edges e_k = -1 + k/128, k = 0..255 (exact in binary) is
    // the largest k with e_k <= x (-1 when x < -1). The floor gives a guess that rounding of
    // x + 1 (tiny |x|) can put one off, so it is corrected by exact comparisons.
    auto edge = [](int k) { return -1.0 + k / 128.0; };
    int k = static_cast<int>(std::floor((std::clamp(x, -2.0, 2.0) + 1.0) * 128.0));
    k = std::clamp(k, -1, 255);
    while (k >= 0 && edge(k) > x) --k;
    while (k < 255 && edge(k + 1) <= x) ++k;
    bins.push_back(k);
  }
  return bins;
}

std::string FormatPrompt(const std::string& task, const std::vector<float>& normalized_state,
                         const PromptOptions& options) {
  const std::string clean = CleanTaskText(task, options.lower_case);
  if (options.format == PromptFormat::kPlain) return clean + "\n";
  FS_CHECK(!normalized_state.empty(), "prompt format discrete_state needs the normalised state");
  std::string state;
  for (int b : DiscretizeState(normalized_state))
    state += (state.empty() ? "" : " ") + std::to_string(b);
  return StrCat("Task: ", clean, ", State: ", state, ";\nAction: ");
}

TokenizedPrompt TokenizePrompt(const Tokenizer& tokenizer, const std::string& task,
                               const std::vector<float>& normalized_state,
                               const PromptOptions& options) {
  FS_CHECK(options.max_len > 0, "prompt max_len must be positive, got ", options.max_len);
  std::vector<int> ids = {tokenizer.bos_id()};
  if (options.format == PromptFormat::kPlain) {
    // openpi encodes "\n" on its own as the start-of-answer token.
    for (int id : tokenizer.Encode(CleanTaskText(task, options.lower_case))) ids.push_back(id);
    for (int id : tokenizer.Encode("\n")) ids.push_back(id);
  } else {
    for (int id : tokenizer.Encode(FormatPrompt(task, normalized_state, options)))
      ids.push_back(id);
  }
  TokenizedPrompt out;
  out.full_tokens = static_cast<int>(ids.size());
  out.truncated = out.full_tokens > options.max_len;
  out.num_tokens = std::min(out.full_tokens, options.max_len);
  ids.resize(options.max_len, tokenizer.pad_id());
  out.ids = std::move(ids);
  out.mask.assign(options.max_len, 0);
  std::fill(out.mask.begin(), out.mask.begin() + out.num_tokens, 1);
  return out;
}

}  // namespace foresight::text
