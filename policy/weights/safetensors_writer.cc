#include "policy/weights/safetensors_writer.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"

namespace foresight::weights {
namespace {

std::uint64_t NumBytes(const TensorSource& t, const std::string& path) {
  std::uint64_t n = DTypeSize(t.dtype);
  for (std::int64_t d : t.shape) {
    FS_CHECK(d >= 0, path, ": tensor '", t.name, "' has negative dimension ", d);
    n *= static_cast<std::uint64_t>(d);
  }
  return n;
}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) std::fclose(f);
  }
};

}  // namespace

TensorSource BufferSource(std::string name, DType dtype, std::vector<std::int64_t> shape,
                          const void* data) {
  TensorSource s{std::move(name), dtype, std::move(shape), nullptr};
  std::uint64_t n = DTypeSize(dtype);
  for (std::int64_t d : s.shape) n *= static_cast<std::uint64_t>(d < 0 ? 0 : d);
  s.write_bytes = [data, n](const ByteSink& sink) { sink(data, n); };
  return s;
}

void WriteSafetensors(const std::string& path, const std::vector<TensorSource>& tensors,
                      const std::map<std::string, std::string>& metadata) {
  nlohmann::json header = nlohmann::json::object();
  if (!metadata.empty()) header["__metadata__"] = metadata;
  std::set<std::string> names;
  std::vector<std::uint64_t> sizes;
  std::uint64_t offset = 0;
  for (const TensorSource& t : tensors) {
    FS_CHECK(!t.name.empty(), path, ": tensor with an empty name");
    FS_CHECK(t.name != "__metadata__", path, ": '__metadata__' is reserved");
    FS_CHECK(names.insert(t.name).second, path, ": tensor '", t.name, "' given twice");
    FS_CHECK(static_cast<bool>(t.write_bytes), path, ": tensor '", t.name, "' has no data");
    const std::uint64_t n = NumBytes(t, path);
    header[t.name] = {
        {"dtype", DTypeName(t.dtype)}, {"shape", t.shape}, {"data_offsets", {offset, offset + n}}};
    sizes.push_back(n);
    offset += n;
  }
  std::string text;
  try {
    text = header.dump();
  } catch (const nlohmann::json::exception& e) {
    throw Error(StrCat(path, ": cannot encode the header (tensor names and metadata must be "
                             "UTF-8): ", e.what()));
  }
  text.append((8 - text.size() % 8) % 8, ' ');

  const std::string tmp = path + ".tmp";
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(tmp.c_str(), "wb"));
  FS_CHECK(file != nullptr, path, ": cannot create ", tmp, ": ", std::strerror(errno));
  auto put = [&](const void* data, std::size_t bytes) {
    if (bytes > 0 && std::fwrite(data, 1, bytes, file.get()) != bytes) {
      const std::string why = std::strerror(errno);
      file.reset();
      std::remove(tmp.c_str());
      throw Error(StrCat(path, ": write failed: ", why));
    }
  };
  std::uint8_t len[8];
  for (int i = 0; i < 8; ++i) len[i] = static_cast<std::uint8_t>(text.size() >> (8 * i));
  put(len, 8);
  put(text.data(), text.size());
  for (size_t i = 0; i < tensors.size(); ++i) {
    std::uint64_t pushed = 0;
    try {
      tensors[i].write_bytes([&](const void* data, std::size_t bytes) {
        FS_CHECK(pushed + bytes <= sizes[i], path, ": tensor '", tensors[i].name,
                 "' produced more than its ", sizes[i], " bytes");
        put(data, bytes);
        pushed += bytes;
      });
      FS_CHECK(pushed == sizes[i], path, ": tensor '", tensors[i].name, "' produced ", pushed,
               " of its ", sizes[i], " bytes");
    } catch (...) {
      file.reset();
      std::remove(tmp.c_str());
      throw;
    }
  }
  const bool flushed = std::fflush(file.get()) == 0;
  const bool closed = std::fclose(file.release()) == 0;
  if (!flushed || !closed) {
    std::remove(tmp.c_str());
    throw Error(StrCat(path, ": write failed: ", std::strerror(errno)));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(StrCat(path, ": cannot rename ", tmp, ": ", ec.message()));
  }
}

}  // namespace foresight::weights
