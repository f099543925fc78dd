#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/paths.h"
#include "policy/text/prompt.h"
#include "policy/text/sentencepiece_tokenizer.h"
#include "policy/text/tokenizer_config.h"
#include "policy/text/word_tokenizer.h"
#include "tests/policy_io/test_util.h"

namespace foresight::text {
namespace {

using testing_util::ErrorOf;
using testing_util::TempPath;

const std::string kInstructions = "configs/tokenizer/instructions.txt";
const std::string kVocab = "configs/tokenizer/small_vocab.txt";

WordTokenizer Small() { return WordTokenizer::Load(RepoPath(kVocab)); }

TEST(WordTokenizerTest, ShippedVocabIsUpToDateAndCoversAllInstructions) {
  const auto instructions = ReadLines(RepoPath(kInstructions));
  ASSERT_EQ(instructions.size(), 40u);
  const WordTokenizer tok = Small();
  EXPECT_EQ(tok.tokens(), BuildWordVocab(instructions))
      << "stale vocabulary: run `foresight tokenizer build-vocab`";
  for (const std::string& s : instructions) {
    const auto ids = tok.Encode(s);
    EXPECT_EQ(std::count(ids.begin(), ids.end(), tok.unk_id()), 0) << s;
    EXPECT_EQ(tok.Decode(ids), s);
  }
}

TEST(WordTokenizerTest, PromptPiecesAndUnknownWords) {
  const WordTokenizer tok = Small();
  const std::string prompt = "Task: put the bowl on the plate, State: 0 17 255 -1;\nAction:";
  const auto ids = tok.Encode(prompt);
  EXPECT_EQ(std::count(ids.begin(), ids.end(), tok.unk_id()), 0);
  EXPECT_EQ(tok.Decode(ids), prompt);
  const auto unk = tok.Encode("grab the zebra");
  ASSERT_EQ(unk.size(), 3u);
  EXPECT_EQ(unk[0], tok.unk_id());
  EXPECT_EQ(unk[2], tok.unk_id());
  EXPECT_EQ(tok.Encode("PUT")[0], tok.Encode("put")[0]);  // lower-case fallback
  EXPECT_EQ(tok.Encode("1234").size(), 4u);               // unknown number: digit by digit
  EXPECT_THROW(tok.Decode({tok.vocab_size()}), Error);
  EXPECT_EQ(tok.Decode({tok.bos_id(), tok.Encode("bowl")[0], tok.pad_id(), tok.pad_id()}), "bowl");
}

TEST(WordTokenizerTest, BadVocabFilesFailNamingFileAndLine) {
  const std::string p = TempPath("bad_vocab.txt");
  std::ofstream(p) << "<pad>\n<eos>\n<bos>\n<unk>\nbowl\n\nplate\n";
  std::string err = ErrorOf([&] { WordTokenizer::Load(p); });
  EXPECT_NE(err.find(p + ":6"), std::string::npos) << err;
  std::ofstream(p) << "<pad>\n<eos>\n<bos>\n<unk>\nbowl\nbowl\n";
  err = ErrorOf([&] { WordTokenizer::Load(p); });
  EXPECT_NE(err.find("'bowl' appears twice"), std::string::npos) << err;
  std::ofstream(p) << "<eos>\n<pad>\n<bos>\n<unk>\n";
  EXPECT_NE(ErrorOf([&] { WordTokenizer::Load(p); }).find("must be <pad>"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { WordTokenizer::Load(TempPath("nope.txt")); }).find("cannot open"),
            std::string::npos);
}

TEST(PromptTest, CleaningAndDiscreteState) {
  EXPECT_EQ(CleanTaskText("  pick_up the\nbowl \n"), "pick up the bowl");
  EXPECT_EQ(CleanTaskText("Pick Up", /*lower_case=*/true), "pick up");
  // np.digitize(x, np.linspace(-1, 1, 257)[:-1]) - 1
  const std::vector<float> x = {-1.5f, -1.0f, -0.9921875f, -1e-30f, 0.0f, 0.5f, 0.99f, 1.0f, 3.0f};
  EXPECT_EQ(DiscretizeState(x), (std::vector<int>{-1, 0, 1, 127, 128, 192, 254, 255, 255}));
  EXPECT_THROW(DiscretizeState({std::nanf("")}), Error);
  PromptOptions opt;
  opt.format = PromptFormat::kDiscreteState;
  EXPECT_EQ(FormatPrompt("put_the bowl", {0.0f, -1.0f}, opt),
            "Task: put the bowl, State: 128 0;\nAction: ");
  EXPECT_THROW(FormatPrompt("x", {}, opt), Error);
  opt.format = PromptFormat::kPlain;
  EXPECT_EQ(FormatPrompt(" put_the bowl", {}, opt), "put the bowl\n");
}

TEST(PromptTest, BosPaddingMaskAndTruncation) {
  const WordTokenizer tok = Small();
  PromptOptions opt;
  opt.max_len = 12;
  const auto p = TokenizePrompt(tok, "put the bowl on the plate", {}, opt);
  ASSERT_EQ(p.ids.size(), 12u);
  ASSERT_EQ(p.mask.size(), 12u);
  EXPECT_EQ(p.num_tokens, 8);  // BOS + 6 words + "\n"
  EXPECT_FALSE(p.truncated);
  EXPECT_EQ(p.ids[0], tok.bos_id());
  EXPECT_EQ(p.ids[7], tok.Encode("\n")[0]);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(p.mask[i], i < 8 ? 1 : 0);
    if (i >= 8) {
      EXPECT_EQ(p.ids[i], tok.pad_id());
    }
  }
  opt.max_len = 5;
  const auto t = TokenizePrompt(tok, "put the bowl on the plate", {}, opt);
  EXPECT_TRUE(t.truncated);
  EXPECT_EQ(t.full_tokens, 8);
  EXPECT_EQ(t.num_tokens, 5);
  EXPECT_EQ(std::vector<int>(t.ids.begin(), t.ids.end()),
            std::vector<int>(p.ids.begin(), p.ids.begin() + 5));
  opt.max_len = 200;
  opt.format = PromptFormat::kDiscreteState;
  const std::vector<float> state = {0.1f, -0.2f, 0.3f, 0.f, 0.f, 0.f, 0.5f, -0.5f};
  const auto d = TokenizePrompt(tok, "turn on the stove", state, opt);
  const std::vector<int> kept(d.ids.begin() + 1, d.ids.begin() + d.num_tokens);
  EXPECT_EQ(tok.Decode(kept),
            "Task: turn on the stove, State: 140 102 166 128 128 128 192 64;\nAction:");
}

TEST(SentencePieceTest, TrainTinyModelAndRoundTrip) {
  auto sentences = ReadLines(RepoPath(kInstructions));
  for (int i = 0; i < 256; ++i)
    sentences.push_back(StrCat("Task: x, State: ", i, " ", 255 - i, ";"));
  const std::string prefix = TempPath("tiny_spm");
  TrainSentencePiece(sentences, prefix, 400);
  const SentencePieceTokenizer sp(prefix + ".model");
  EXPECT_EQ(sp.pad_id(), 0);
  EXPECT_EQ(sp.eos_id(), 1);
  EXPECT_EQ(sp.bos_id(), 2);
  EXPECT_EQ(sp.unk_id(), 3);
  EXPECT_GE(sp.vocab_size(), 300);
  for (const std::string& s : ReadLines(RepoPath(kInstructions))) {
    EXPECT_EQ(sp.Decode(sp.Encode(s)), s);
  }
  const std::string prompt = "Task: put the bowl on the plate, State: 12 200;\nAction: ";
  EXPECT_EQ(sp.Decode(sp.Encode(prompt)), prompt);
  const auto nl = sp.Encode("\n");
  ASSERT_EQ(nl.size(), 1u);
  EXPECT_EQ(sp.Piece(nl[0]), "\n");
  // Unseen characters fall back to bytes, so nothing is lost.
  EXPECT_EQ(sp.Decode(sp.Encode("zebra #42 ü")), "zebra #42 ü");

  PromptOptions opt;
  opt.max_len = 64;
  const auto p = TokenizePrompt(sp, "put_the bowl on the plate", {}, opt);
  EXPECT_EQ(p.ids[0], 2);
  EXPECT_EQ(p.ids[p.num_tokens - 1], nl[0]);
  EXPECT_EQ(p.ids[p.num_tokens], 0);
  EXPECT_THROW(sp.Decode({-1}), Error);
}

TEST(SentencePieceTest, LoadErrorsNameTheFile) {
  const std::string missing = TempPath("no_such.model");
  EXPECT_NE(ErrorOf([&] { SentencePieceTokenizer t(missing); }).find(missing), std::string::npos);
  const std::string junk = TempPath("junk.model");
  std::ofstream(junk) << "this is not a protobuf";
  const std::string err = ErrorOf([&] { SentencePieceTokenizer t(junk); });
  EXPECT_NE(err.find(junk), std::string::npos) << err;
}

TEST(TokenizerConfigTest, ShippedConfigsParseAndSmallFitsEveryPrompt) {
  const TokenizerConfig small = LoadTokenizerConfig(RepoPath("configs/tokenizer/small.yaml"));
  const auto tok = MakeTokenizer(small);
  PromptOptions opt = small.prompt;
  for (PromptFormat f : {PromptFormat::kPlain, PromptFormat::kDiscreteState}) {
    opt.format = f;
    for (const std::string& s : ReadLines(RepoPath(kInstructions))) {
      const auto p = TokenizePrompt(*tok, s, std::vector<float>(8, -1.5f), opt);
      EXPECT_FALSE(p.truncated) << s << " needs " << p.full_tokens;
      EXPECT_EQ(std::count(p.ids.begin(), p.ids.end(), tok->unk_id()), 0) << s;
    }
  }
  const TokenizerConfig pg = LoadTokenizerConfig(RepoPath("configs/tokenizer/paligemma.yaml"));
  EXPECT_EQ(pg.type, "sentencepiece");
  EXPECT_EQ(pg.prompt.max_len, 200);
  TokenizerConfig absent = pg;
  absent.path = TempPath("absent_tokenizer.model");
  EXPECT_NE(ErrorOf([&] { MakeTokenizer(absent); }).find(absent.path), std::string::npos);

  const std::string bad = TempPath("bad_tok.yaml");
  std::ofstream(bad) << "type: word\npath: x\nmax_lenn: 3\n";
  EXPECT_NE(ErrorOf([&] { LoadTokenizerConfig(bad); }).find("max_lenn"), std::string::npos);
  std::ofstream(bad) << "type: word\npath: x\nprompt_format: fancy\n";
  EXPECT_NE(ErrorOf([&] { LoadTokenizerConfig(bad); }).find("fancy"), std::string::npos);
}

}  // namespace
}  // namespace foresight::text
