// π0.5 prompt formats, tokenised and padded to a fixed length (torch-free).
//
// As openpi's PaligemmaTokenizer: the task is cleaned (strip, "_" and "\n" -> " "), then
//   plain:          [BOS] + Encode(clean) + Encode("\n")                (pi05_libero, pi0)
//   discrete state: [BOS] + Encode("Task: {clean}, State: {s0 s1 ...};\nAction: ")
// where s_i = digitize(x_i, linspace(-1, 1, 257)[:-1]) - 1 on the normalised, unpadded state
// (0..255, -1 below -1), then right-padded with pad ids to max_len with mask false, or cut to
// max_len (flagged) when longer.
#ifndef FORESIGHT_POLICY_TEXT_PROMPT_H_
#define FORESIGHT_POLICY_TEXT_PROMPT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "policy/text/tokenizer.h"

namespace foresight::text {

enum class PromptFormat { kPlain, kDiscreteState };

// "plain" / "discrete_state"; throws foresight::Error otherwise.
PromptFormat ParsePromptFormat(const std::string& name);
const char* PromptFormatName(PromptFormat format);

struct PromptOptions {
  PromptFormat format = PromptFormat::kPlain;
  int max_len = 200;  // tokens, openpi's pi05 default
  // openpi's π0.5 tokenizer keeps case; LIBERO instructions are lower-case anyway.
  bool lower_case = false;
};

struct TokenizedPrompt {
  std::vector<int> ids;            // max_len ids, pad_id after the prompt
  std::vector<std::uint8_t> mask;  // max_len flags, 1 for prompt tokens
  int num_tokens = 0;              // prompt tokens kept (= count of mask 1)
  int full_tokens = 0;             // prompt tokens before truncation
  bool truncated = false;          // full_tokens > max_len
};

// openpi's cleaning: strip surrounding whitespace, "_" and "\n" become spaces; optional
// lower-casing.
std::string CleanTaskText(const std::string& task, bool lower_case = false);

// 256-bin discretisation of a normalised state (expected in [-1, 1]); throws on NaN/inf.
std::vector<int> DiscretizeState(const std::vector<float>& normalized_state);

// The prompt text (before BOS) for the format; `normalized_state` is used (and required) only
// by kDiscreteState.
std::string FormatPrompt(const std::string& task, const std::vector<float>& normalized_state,
                         const PromptOptions& options);

// Tokenises, adds BOS and pads/truncates to options.max_len.
TokenizedPrompt TokenizePrompt(const Tokenizer& tokenizer, const std::string& task,
                               const std::vector<float>& normalized_state,
                               const PromptOptions& options);

}  // namespace foresight::text

#endif  // FORESIGHT_POLICY_TEXT_PROMPT_H_
