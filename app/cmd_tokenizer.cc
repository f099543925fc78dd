// `foresight tokenizer ...`: rebuild the small config's vocabulary and show how prompts
// tokenise.
//   foresight tokenizer build-vocab [--instructions configs/tokenizer/instructions.txt]
//                                   [--out configs/tokenizer/small_vocab.txt]
//   foresight tokenizer encode (--vocab FILE | --spm tokenizer.model) [--format discrete_state
//                              --state 0.1,-0.3,...] [--max-len 200] TEXT
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "app/command.h"
#include "core/error.h"
#include "core/paths.h"
#include "policy/text/prompt.h"
#include "policy/text/sentencepiece_tokenizer.h"
#include "policy/text/word_tokenizer.h"

namespace foresight::app {
namespace {

struct VocabArgs {
  std::string instructions = "configs/tokenizer/instructions.txt";
  std::string out = "configs/tokenizer/small_vocab.txt";
};

struct EncodeArgs {
  std::string vocab, spm, text, format = "plain", state;
  int max_len = 200;
};

void RunBuildVocab(const VocabArgs& a) {
  const std::string in = RepoPath(a.instructions), out = RepoPath(a.out);
  const auto lines = text::ReadLines(in);
  FS_CHECK(!lines.empty(), in, ": no instructions");
  const auto vocab = text::BuildWordVocab(lines);
  text::WriteWordVocab(out, vocab,
                       StrCat("foresight small word vocabulary: ", vocab.size(), " tokens from ",
                              lines.size(), " instructions in ", a.instructions,
                              ".\nRebuild: foresight tokenizer build-vocab --instructions ",
                              a.instructions, " --out ", a.out));
  std::printf("wrote %s: %zu tokens from %zu instructions\n", out.c_str(), vocab.size(),
              lines.size());
}

std::vector<float> ParseState(const std::string& s) {
  std::vector<float> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stof(item, &used));
      FS_CHECK(used == item.size(), "--state: '", item, "' is not a number");
    } catch (const std::logic_error&) {
      throw Error(StrCat("--state: '", item, "' is not a number"));
    }
  }
  return v;
}

void RunEncode(const EncodeArgs& a) {
  FS_CHECK(a.vocab.empty() != a.spm.empty(), "give exactly one of --vocab and --spm");
  std::unique_ptr<text::Tokenizer> tok;
  if (!a.spm.empty()) {
    tok = std::make_unique<text::SentencePieceTokenizer>(a.spm);
  } else {
    tok = std::make_unique<text::WordTokenizer>(text::WordTokenizer::Load(RepoPath(a.vocab)));
  }
  text::PromptOptions opt;
  opt.format = text::ParsePromptFormat(a.format);
  opt.max_len = a.max_len;
  const std::vector<float> state = ParseState(a.state);
  const auto p = text::TokenizePrompt(*tok, a.text, state, opt);
  std::printf("prompt: \"%s\"\n", text::FormatPrompt(a.text, state, opt).c_str());
  std::printf("tokens: %d of max_len %d%s\nids:", p.num_tokens, opt.max_len,
              p.truncated ? StrCat(" (TRUNCATED from ", p.full_tokens, ")").c_str() : "");
  for (int i = 0; i < p.num_tokens; ++i) std::printf(" %d", p.ids[i]);
  std::vector<int> kept(p.ids.begin(), p.ids.begin() + p.num_tokens);
  std::printf("\ndecoded: \"%s\"\n", tok->Decode(kept).c_str());
}

void AddTokenizerCommand(CLI::App& root) {
  CLI::App* cmd = root.add_subcommand("tokenizer", "Small vocabulary and prompt tokenisation");
  cmd->require_subcommand(1);
  auto v = std::make_shared<VocabArgs>();
  CLI::App* build = cmd->add_subcommand("build-vocab", "Rebuild the small word vocabulary");
  build->add_option("--instructions", v->instructions, "instruction list, one per line");
  build->add_option("--out", v->out, "vocabulary file to write");
  build->callback([v] { RunBuildVocab(*v); });

  auto e = std::make_shared<EncodeArgs>();
  CLI::App* enc = cmd->add_subcommand("encode", "Tokenise a task in a π0.5 prompt format");
  enc->add_option("text", e->text, "the task instruction")->required();
  enc->add_option("--vocab", e->vocab, "word vocabulary (e.g. configs/tokenizer/small_vocab.txt)");
  enc->add_option("--spm", e->spm, "SentencePiece model (e.g. PaliGemma tokenizer.model)");
  enc->add_option("--format", e->format, "plain or discrete_state");
  enc->add_option("--state", e->state, "normalised state, comma-separated (discrete_state)");
  enc->add_option("--max-len", e->max_len, "padded prompt length in tokens");
  enc->callback([e] { RunEncode(*e); });
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddTokenizerCommand);

}  // namespace foresight::app
