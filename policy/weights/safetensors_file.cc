#include "policy/weights/safetensors_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"

namespace foresight::weights {
namespace {

using nlohmann::json;

std::uint64_t ReadLe64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// Reads a non-negative JSON integer; throws with `what` naming the field otherwise.
std::uint64_t Unsigned(const json& v, const std::string& what) {
  FS_CHECK(v.is_number_unsigned(), what, " must be a non-negative integer, got ", v.dump());
  return v.get<std::uint64_t>();
}

TensorInfo ParseEntry(const std::string& file, const std::string& name, const json& entry,
                      std::uint64_t data_bytes) {
  const std::string where = StrCat(file, ": tensor '", name, "'");
  FS_CHECK(entry.is_object(), where, ": header entry must be an object, got ", entry.dump());
  for (const char* key : {"dtype", "shape", "data_offsets"}) {
    FS_CHECK(entry.contains(key), where, ": header entry lacks '", key, "'");
  }
  TensorInfo info;
  info.name = name;
  const json& dtype = entry["dtype"];
  FS_CHECK(dtype.is_string(), where, ": dtype must be a string, got ", dtype.dump());
  const auto parsed = ParseDType(dtype.get<std::string>());
  FS_CHECK(parsed.has_value(), where, ": unknown or unsupported dtype '", dtype.get<std::string>(),
           "' (supported: F64 F32 F16 BF16 I64 I32 I16 I8 U8 BOOL)");
  info.dtype = *parsed;

  const json& shape = entry["shape"];
  FS_CHECK(shape.is_array(), where, ": shape must be an array, got ", shape.dump());
  std::uint64_t numel = 1;
  for (const json& d : shape) {
    const std::uint64_t dim = Unsigned(d, where + ": shape entry");
    FS_CHECK(dim <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()), where,
             ": shape entry ", dim, " is too large");
    FS_CHECK(dim == 0 || numel <= std::numeric_limits<std::uint64_t>::max() / dim, where,
             ": shape ", shape.dump(), " overflows");
    numel *= dim;
    info.shape.push_back(static_cast<std::int64_t>(dim));
  }
  const json& offsets = entry["data_offsets"];
  FS_CHECK(offsets.is_array() && offsets.size() == 2, where,
           ": data_offsets must be [begin, end], got ", offsets.dump());
  info.begin = Unsigned(offsets[0], where + ": data_offsets[0]");
  info.end = Unsigned(offsets[1], where + ": data_offsets[1]");
  FS_CHECK(info.begin <= info.end, where, ": data_offsets [", info.begin, ", ", info.end,
           "] end before begin");
  FS_CHECK(info.end <= data_bytes, where, ": data_offsets [", info.begin, ", ", info.end,
           "] out of range: the data section holds ", data_bytes,
           " bytes (file truncated or header corrupt)");
  const std::uint64_t elem = DTypeSize(info.dtype);
  FS_CHECK(numel <= std::numeric_limits<std::uint64_t>::max() / elem, where, ": shape ",
           shape.dump(), " overflows");
  FS_CHECK(info.nbytes() == numel * elem, where, ": data_offsets span ", info.nbytes(),
           " bytes but dtype ", DTypeName(info.dtype), " x shape ", ShapeString(info.shape),
           " needs ", numel * elem);
  return info;
}

}  // namespace

std::int64_t TensorInfo::numel() const {
  std::int64_t n = 1;
  for (std::int64_t d : shape) n *= d;
  return n;
}

std::string ShapeString(const std::vector<std::int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

SafetensorsFile SafetensorsFile::Open(const std::string& path) {
  static_assert(sizeof(void*) == 8, "safetensors mapping needs a 64-bit address space");
  SafetensorsFile f;
  f.path_ = path;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  FS_CHECK(fd >= 0, path, ": cannot open: ", std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(StrCat(path, ": not a regular file"));
  }
  f.file_bytes_ = static_cast<std::uint64_t>(st.st_size);
  if (f.file_bytes_ < 8) {
    ::close(fd);
    throw Error(StrCat(path, ": truncated: ", f.file_bytes_,
                       " bytes, a safetensors file needs at least the 8-byte header length"));
  }
  void* m = ::mmap(nullptr, f.file_bytes_, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  FS_CHECK(m != MAP_FAILED, path, ": mmap failed: ", std::strerror(errno));
  f.map_ = static_cast<const std::uint8_t*>(m);

  // From here on `f` owns the mapping, so a throw unmaps it.
  f.header_bytes_ = ReadLe64(f.map_);
  FS_CHECK(f.header_bytes_ <= f.file_bytes_ - 8, path, ": header length ", f.header_bytes_,
           " exceeds the file size ", f.file_bytes_, " (truncated or not a safetensors file)");
  FS_CHECK(f.header_bytes_ <= kMaxHeaderBytes, path, ": header length ", f.header_bytes_,
           " exceeds the ", kMaxHeaderBytes, "-byte limit (not a safetensors file?)");
  FS_CHECK(f.header_bytes_ >= 2, path, ": header of ", f.header_bytes_, " bytes cannot hold JSON");
  const std::uint64_t data_bytes = f.file_bytes_ - 8 - f.header_bytes_;

  const char* text = reinterpret_cast<const char*>(f.map_ + 8);
  std::set<std::string> seen;
  std::string duplicate;
  json::parser_callback_t on_event = [&](int depth, json::parse_event_t event, json& parsed) {
    if (depth == 1 && event == json::parse_event_t::key) {
      const std::string key = parsed.get<std::string>();
      if (!seen.insert(key).second && duplicate.empty()) duplicate = key;
    }
    return true;
  };
  json header;
  try {
    header = json::parse(text, text + f.header_bytes_, on_event);
  } catch (const json::exception& e) {
    throw Error(StrCat(path, ": header is not valid JSON: ", e.what()));
  }
  FS_CHECK(duplicate.empty(), path, ": header names '", duplicate, "' twice");
  FS_CHECK(header.is_object(), path, ": header must be a JSON object, got a ", header.type_name());

  for (auto it = header.begin(); it != header.end(); ++it) {
    if (it.key() == "__metadata__") {
      FS_CHECK(it->is_object(), path, ": __metadata__ must be an object of strings");
      for (auto m_it = it->begin(); m_it != it->end(); ++m_it) {
        FS_CHECK(m_it->is_string(), path, ": __metadata__ field '", m_it.key(),
                 "' must be a string, got ", m_it->dump());
        f.metadata_[m_it.key()] = m_it->get<std::string>();
      }
      continue;
    }
    f.tensors_.push_back(ParseEntry(path, it.key(), *it, data_bytes));
  }

  // Overlap check on the tensors sorted by begin offset; empty tensors occupy no bytes.
  std::vector<const TensorInfo*> by_offset;
  for (const TensorInfo& t : f.tensors_) {
    if (t.nbytes() > 0) by_offset.push_back(&t);
  }
  std::sort(by_offset.begin(), by_offset.end(),
            [](const TensorInfo* a, const TensorInfo* b) { return a->begin < b->begin; });
  for (size_t i = 1; i < by_offset.size(); ++i) {
    const TensorInfo& a = *by_offset[i - 1];
    const TensorInfo& b = *by_offset[i];
    FS_CHECK(b.begin >= a.end, path, ": tensor '", b.name, "' bytes [", b.begin, ", ", b.end,
             ") overlap tensor '", a.name, "' bytes [", a.begin, ", ", a.end, ")");
  }
  std::sort(f.tensors_.begin(), f.tensors_.end(),
            [](const TensorInfo& a, const TensorInfo& b) { return a.name < b.name; });
  return f;
}

SafetensorsFile::SafetensorsFile(SafetensorsFile&& other) noexcept { *this = std::move(other); }

SafetensorsFile& SafetensorsFile::operator=(SafetensorsFile&& other) noexcept {
  if (this != &other) {
    Unmap();
    path_ = std::move(other.path_);
    file_bytes_ = other.file_bytes_;
    header_bytes_ = other.header_bytes_;
    map_ = other.map_;
    tensors_ = std::move(other.tensors_);
    metadata_ = std::move(other.metadata_);
    other.map_ = nullptr;
    other.file_bytes_ = 0;
  }
  return *this;
}

SafetensorsFile::~SafetensorsFile() { Unmap(); }

void SafetensorsFile::Unmap() {
  if (map_ != nullptr) ::munmap(const_cast<std::uint8_t*>(map_), file_bytes_);
  map_ = nullptr;
}

const TensorInfo* SafetensorsFile::Find(const std::string& name) const {
  auto it = std::lower_bound(tensors_.begin(), tensors_.end(), name,
                             [](const TensorInfo& t, const std::string& n) { return t.name < n; });
  return (it != tensors_.end() && it->name == name) ? &*it : nullptr;
}

const TensorInfo& SafetensorsFile::Get(const std::string& name) const {
  const TensorInfo* t = Find(name);
  FS_CHECK(t != nullptr, path_, ": no tensor named '", name, "'");
  return *t;
}

const std::uint8_t* SafetensorsFile::Data(const TensorInfo& info) const {
  return map_ + 8 + header_bytes_ + info.begin;
}

void SafetensorsFile::Release(const TensorInfo& info) const {
  if (info.nbytes() == 0) return;
  const std::uintptr_t page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const std::uintptr_t lo = reinterpret_cast<std::uintptr_t>(Data(info));
  const std::uintptr_t hi = lo + info.nbytes();
  // Only whole pages inside the tensor: neighbours may still be in use.
  const std::uintptr_t first = (lo + page - 1) / page * page;
  const std::uintptr_t last = hi / page * page;
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_DONTNEED);
}

}  // namespace foresight::weights
