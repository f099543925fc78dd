#include "policy/text/word_tokenizer.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>

#include "core/error.h"
#include "policy/text/prompt.h"

namespace foresight::text {
namespace {

constexpr const char* kSpecials[] = {"<pad>", "<eos>", "<bos>", "<unk>"};
constexpr const char* kPunctuation[] = {",", ";", ":", ".", "-", "'", "(", ")"};
constexpr const char* kPromptWords[] = {"Task", "State", "Action"};

bool IsLetter(unsigned char c) { return std::isalpha(c) || c >= 0x80; }
bool IsDigit(unsigned char c) { return std::isdigit(c) != 0; }

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool NoSpaceBefore(const std::string& t) {
  return t == "," || t == ";" || t == ":" || t == "." || t == ")" || t == "'" || t == kNewlineToken;
}

}  // namespace

std::vector<std::string> SplitWords(const std::string& text) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = text[i];
    if (c == '\n') {
      out.push_back(kNewlineToken);
      ++i;
    } else if (std::isspace(c)) {
      ++i;
    } else if (IsLetter(c)) {
      size_t j = i;
      while (j < text.size() && IsLetter(text[j])) ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    } else if (IsDigit(c) || (c == '-' && i + 1 < text.size() && IsDigit(text[i + 1]))) {
      size_t j = i + 1;
      while (j < text.size() && IsDigit(text[j])) ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    } else {
      out.push_back(std::string(1, static_cast<char>(c)));
      ++i;
    }
  }
  return out;
}

WordTokenizer::WordTokenizer(std::vector<std::string> tokens, std::string source)
    : source_(std::move(source)), tokens_(std::move(tokens)) {
  FS_CHECK(tokens_.size() >= 4, source_, ": vocabulary needs at least the 4 special tokens");
  for (int i = 0; i < 4; ++i) {
    FS_CHECK(tokens_[i] == kSpecials[i], source_, ": token ", i, " must be ", kSpecials[i],
             ", got '", tokens_[i], "'");
  }
  for (size_t i = 0; i < tokens_.size(); ++i) {
    FS_CHECK(!tokens_[i].empty(), source_, ": token ", i, " is empty");
    auto [it, inserted] = ids_.emplace(tokens_[i], static_cast<int>(i));
    FS_CHECK(inserted, source_, ": token '", tokens_[i], "' appears twice (ids ", it->second,
             " and ", i, ")");
  }
}

WordTokenizer WordTokenizer::Load(const std::string& path) {
  std::ifstream in(path);
  FS_CHECK(in.good(), path, ": cannot open vocabulary file");
  std::vector<std::string> tokens;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (tokens.empty() && line.rfind("# ", 0) == 0) continue;
    FS_CHECK(!line.empty(), path, ":", line_no, ": empty token line");
    FS_CHECK(line.find_first_of(" \t\r") == std::string::npos, path, ":", line_no, ": token '",
             line, "' contains whitespace");
    tokens.push_back(line);
  }
  return WordTokenizer(std::move(tokens), path);
}

int WordTokenizer::Lookup(const std::string& piece) const {
  auto it = ids_.find(piece);
  if (it != ids_.end()) return it->second;
  it = ids_.find(Lower(piece));
  return it != ids_.end() ? it->second : -1;
}

std::vector<int> WordTokenizer::Encode(const std::string& text) const {
  std::vector<int> ids;
  for (const std::string& piece : SplitWords(text)) {
    const int id = Lookup(piece);
    if (id >= 0) {
      ids.push_back(id);
    } else if (IsDigit(piece.back()) && (IsDigit(piece[0]) || piece[0] == '-')) {
      for (char c : piece) {  // unknown number: digit by digit
        const int d = Lookup(std::string(1, c));
        ids.push_back(d >= 0 ? d : unk_id());
      }
    } else {
      ids.push_back(unk_id());
    }
  }
  return ids;
}

std::string WordTokenizer::Decode(const std::vector<int>& ids) const {
  std::string out;
  bool after_newline = true;
  for (int id : ids) {
    FS_CHECK(id >= 0 && id < vocab_size(), source_, ": token id ", id, " outside [0, ",
             vocab_size(), ")");
    if (id == pad_id() || id == bos_id() || id == eos_id()) continue;
    const std::string& t = tokens_[id];
    if (!after_newline && !NoSpaceBefore(t) && !out.empty() && out.back() != '(') out += ' ';
    out += t == kNewlineToken ? "\n" : t;
    after_newline = t == kNewlineToken;
  }
  return out;
}

std::vector<std::string> BuildWordVocab(const std::vector<std::string>& instructions) {
  std::vector<std::string> vocab(std::begin(kSpecials), std::end(kSpecials));
  vocab.push_back(kNewlineToken);
  vocab.insert(vocab.end(), std::begin(kPunctuation), std::end(kPunctuation));
  vocab.insert(vocab.end(), std::begin(kPromptWords), std::end(kPromptWords));
  vocab.push_back("-1");
  for (int i = 0; i < 256; ++i) vocab.push_back(std::to_string(i));
  std::set<std::string> fixed(vocab.begin(), vocab.end());
  std::set<std::string> words;
  for (const std::string& s : instructions) {
    for (const std::string& w : SplitWords(CleanTaskText(s))) {
      if (fixed.count(w) == 0) words.insert(w);
    }
  }
  vocab.insert(vocab.end(), words.begin(), words.end());
  return vocab;
}

void WriteWordVocab(const std::string& path, const std::vector<std::string>& tokens,
                    const std::string& comment) {
  std::ofstream out(path);
  FS_CHECK(out.good(), path, ": cannot write vocabulary");
  size_t start = 0;
  while (start <= comment.size() && !comment.empty()) {
    const size_t end = comment.find('\n', start);
    out << "# " << comment.substr(start, end - start) << "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  for (const std::string& t : tokens) out << t << "\n";
  out.flush();
  FS_CHECK(out.good(), path, ": write failed");
}

std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path);
  FS_CHECK(in.good(), path, ": cannot open");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    const size_t b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    const size_t e = line.find_last_not_of(" \t\r");
    lines.push_back(line.substr(b, e - b + 1));
  }
  return lines;
}

}  // namespace foresight::text
