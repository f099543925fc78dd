#include "bench/records/jsonl.h"

#ifdef FORESIGHT_HAVE_ZLIB
#include <zlib.h>
#endif

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/strings.h"

namespace foresight {

namespace {

// The whole decompressed text of a gzip file (a packed log is read once, by report and compare).
std::string ReadGzip(const std::string& path) {
#ifndef FORESIGHT_HAVE_ZLIB
  throw Error(StrCat(path,
                     ": this build has no zlib (install zlib1g-dev and rebuild), or unpack "
                     "it with gunzip -k"));
#else
  gzFile f = gzopen(path.c_str(), "rb");
  FS_CHECK(f != nullptr, path, ": cannot be read");
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof(buf))) > 0) text.append(buf, static_cast<size_t>(n));
  int err = Z_OK;
  const std::string msg = n < 0 ? gzerror(f, &err) : "";
  gzclose(f);
  FS_CHECK(n == 0, path, ": not a readable gzip file (", msg, ")");
  return text;
#endif
}

}  // namespace

bool IsPackedLog(const std::string& path) { return EndsWith(path, ".jsonl.gz"); }

EpisodeLog ReadEpisodeLog(const std::string& path) {
  EpisodeLog log;
  std::ifstream file;
  std::istringstream packed;
  std::istream* stream = &file;
  if (IsPackedLog(path)) {
    if (!std::filesystem::exists(path)) return log;
    packed.str(ReadGzip(path));
    stream = &packed;
  } else {
    file.open(path, std::ios::binary);
    if (!file) {
      FS_CHECK(!std::filesystem::exists(path), path, ": cannot be read");
      return log;
    }
  }
  std::istream& in = *stream;
  // streamed line by line: a full sweep's log is large
  std::string line;
  long long offset = 0;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    const bool complete = !in.eof();  // getline stopped at a newline, not at the file's end
    offset += static_cast<long long>(line.size()) + (complete ? 1 : 0);
    const std::string where = StrCat(path, ":", line_no);
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      if (complete) log.valid_bytes = offset;
      continue;
    }
    nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) {
      // a packed log was written whole: a cut last line there is damage, not an interrupted run
      FS_CHECK(!complete && !IsPackedLog(path), where, ": not valid JSON");
      log.truncated_tail = true;  // an interrupted write: that episode will be rerun
      break;
    }
    EpisodeRecord rec = EpisodeRecordFromJson(j, where);
    const std::string key = EpisodeKey(rec);
    FS_CHECK(log.completed.insert(key).second, where, ": duplicate episode ", key);
    log.records.push_back(std::move(rec));
    // a whole object that lost only its newline is kept; the writer restores the newline
    log.valid_bytes = offset;
  }
  return log;
}

std::string EpisodeLogWriter::Prepare(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  return path;
}

EpisodeLogWriter::EpisodeLogWriter(const std::string& path)
    : path_(Prepare(path)), lock_(path_, "episode log") {
  namespace fs = std::filesystem;
  const fs::path p(path);
  bool needs_newline = false;
  if (fs::exists(p)) {
    const EpisodeLog log = ReadEpisodeLog(path);
    const auto size = static_cast<long long>(fs::file_size(p));
    if (log.valid_bytes < size) {
      fs::resize_file(p, static_cast<std::uintmax_t>(log.valid_bytes));  // drop the partial line
    }
    if (log.valid_bytes > 0) {
      std::ifstream in(path, std::ios::binary);
      in.seekg(log.valid_bytes - 1);
      needs_newline = in.get() != '\n';
    }
  }
  file_ = std::fopen(path.c_str(), "ab");
  FS_CHECK(file_ != nullptr, path, ": cannot be opened for appending");
  if (needs_newline) std::fputc('\n', file_);
}

EpisodeLogWriter::~EpisodeLogWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void EpisodeLogWriter::Append(const EpisodeRecord& rec) {
  const std::string line = ToJson(rec).dump() + "\n";
  FS_CHECK(
      std::fwrite(line.data(), 1, line.size(), file_) == line.size() && std::fflush(file_) == 0,
      path_, ": write failed");
}

}  // namespace foresight
