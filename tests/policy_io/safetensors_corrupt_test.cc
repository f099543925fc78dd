// Corrupt, truncated and malformed safetensors files must fail with a foresight::Error that
// names the file (and the tensor where there is one), never crash or read garbage.
#include <gtest/gtest.h>

#include <filesystem>

#include "policy/weights/safetensors_file.h"
#include "policy/weights/safetensors_writer.h"
#include "tests/policy_io/test_util.h"

namespace foresight::weights {
namespace {

using testing_util::ErrorOf;
using testing_util::ReadBytes;
using testing_util::TempPath;
using testing_util::WriteBytes;

std::vector<std::uint8_t> Raw(const std::string& header, size_t data_bytes,
                              std::uint64_t header_len_override = 0) {
  const std::uint64_t n = header_len_override ? header_len_override : header.size();
  std::vector<std::uint8_t> b;
  b.reserve(8 + header.size() + data_bytes);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(n >> (8 * i)));
  for (char c : header) b.push_back(static_cast<std::uint8_t>(c));
  b.resize(b.size() + data_bytes, 0x3f);
  return b;
}

// Writes `bytes`, opens it and returns the error message.
std::string OpenError(const std::string& name, const std::vector<std::uint8_t>& bytes) {
  const std::string path = TempPath(name);
  WriteBytes(path, bytes);
  const std::string err = ErrorOf([&] { SafetensorsFile::Open(path); });
  EXPECT_NE(err.find(path), std::string::npos) << "message must name the file: " << err;
  return err;
}

void ExpectContains(const std::string& err, const std::string& what) {
  EXPECT_NE(err.find(what), std::string::npos) << "expected '" << what << "' in: " << err;
}

std::vector<std::uint8_t> ValidFile() {
  static const std::vector<std::uint8_t> bytes = [] {
    std::vector<float> a(12, 1.0f), b(6, 2.0f);
    const std::string path = TempPath("valid.safetensors");
    WriteSafetensors(path,
                     {BufferSource("layer.a", DType::kF32, {3, 4}, a.data()),
                      BufferSource("layer.b", DType::kF32, {6}, b.data())},
                     {{"k", "v"}});
    return ReadBytes(path);
  }();
  return bytes;
}

TEST(SafetensorsCorruptTest, ValidFileOpens) {
  const std::string path = TempPath("valid_copy.safetensors");
  WriteBytes(path, ValidFile());
  EXPECT_EQ(SafetensorsFile::Open(path).tensors().size(), 2u);
}

TEST(SafetensorsCorruptTest, MissingAndEmptyFiles) {
  ExpectContains(ErrorOf([] { SafetensorsFile::Open(TempPath("does_not_exist")); }), "cannot open");
  ExpectContains(OpenError("empty.safetensors", {}), "truncated");
  ExpectContains(OpenError("four.safetensors", {1, 2, 3, 4}), "truncated");
}

TEST(SafetensorsCorruptTest, TruncatedInsideHeaderOrData) {
  auto bytes = ValidFile();
  auto cut_header = bytes;
  cut_header.resize(20);
  ExpectContains(OpenError("cut_header.safetensors", cut_header), "exceeds the file size");
  auto cut_data = bytes;
  cut_data.resize(bytes.size() - 3);
  const std::string err = OpenError("cut_data.safetensors", cut_data);
  ExpectContains(err, "out of range");
  ExpectContains(err, "'layer.b'");  // the last tensor is the one cut short
}

TEST(SafetensorsCorruptTest, HeaderLengthBeyondFileOrLimit) {
  auto bytes = ValidFile();
  bytes[7] = 0x7f;  // header length ~ 9e18
  ExpectContains(OpenError("huge_len.safetensors", bytes), "exceeds the file size");
  // A (sparse) file large enough to hold a header over the limit.
  const std::string path = TempPath("big_header.safetensors");
  WriteBytes(path, Raw("{}", 0, kMaxHeaderBytes + 8));
  std::filesystem::resize_file(path, kMaxHeaderBytes + 64);
  ExpectContains(ErrorOf([&] { SafetensorsFile::Open(path); }), "limit");
}

TEST(SafetensorsCorruptTest, BadJson) {
  auto bytes = ValidFile();
  bytes[8 + 5] = '\x01';
  ExpectContains(OpenError("bad_json.safetensors", bytes), "not valid JSON");
  ExpectContains(OpenError("not_object.safetensors", Raw("[1, 2]  ", 0)), "JSON object");
  ExpectContains(OpenError("garbage.safetensors", Raw("PK\x03\x04garbage!", 0)), "not valid JSON");
  ExpectContains(
      OpenError("dup.safetensors", Raw(R"({"a":{"dtype":"U8","shape":[1],"data_offsets":[0,1]},)"
                                       R"("a":{"dtype":"U8","shape":[1],"data_offsets":[1,2]}})",
                                       2)),
      "names 'a' twice");
}

TEST(SafetensorsCorruptTest, BadEntries) {
  struct Case {
    const char* name;
    std::string header;
    size_t data;
    const char* expect;
  };
  const Case cases[] = {
      {"unknown_dtype", R"({"w":{"dtype":"F8_E4M3","shape":[2],"data_offsets":[0,2]}})", 2,
       "unsupported dtype 'F8_E4M3'"},
      {"dtype_not_string", R"({"w":{"dtype":4,"shape":[2],"data_offsets":[0,8]}})", 8,
       "dtype must be a string"},
      {"size_mismatch", R"({"w":{"dtype":"F32","shape":[2,3],"data_offsets":[0,20]}})", 24,
       "needs 24"},
      {"out_of_range", R"({"w":{"dtype":"U8","shape":[40],"data_offsets":[0,40]}})", 10,
       "out of range"},
      {"end_before_begin", R"({"w":{"dtype":"U8","shape":[0],"data_offsets":[8,4]}})", 10,
       "end before begin"},
      {"negative_dim", R"({"w":{"dtype":"U8","shape":[-2],"data_offsets":[0,2]}})", 2,
       "non-negative integer"},
      {"float_dim", R"({"w":{"dtype":"U8","shape":[2.5],"data_offsets":[0,2]}})", 2,
       "non-negative integer"},
      {"overflow", R"({"w":{"dtype":"F64","shape":[4294967296,4294967296],"data_offsets":[0,8]}})",
       8, "overflows"},
      {"no_offsets", R"({"w":{"dtype":"U8","shape":[2]}})", 2, "lacks 'data_offsets'"},
      {"offsets_shape", R"({"w":{"dtype":"U8","shape":[2],"data_offsets":[0]}})", 2,
       "data_offsets must be [begin, end]"},
      {"entry_not_object", R"({"w":[1,2]})", 0, "must be an object"},
      {"overlap",
       R"({"a":{"dtype":"F32","shape":[4],"data_offsets":[0,16]},)"
       R"("b":{"dtype":"F32","shape":[2],"data_offsets":[8,16]}})",
       16, "overlap"},
      {"metadata_not_string", R"({"__metadata__":{"step":5}})", 0, "'step' must be a string"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string err = OpenError(StrCat(c.name, ".safetensors"), Raw(c.header, c.data));
    ExpectContains(err, c.expect);
    if (std::string(c.header).find("\"w\"") != std::string::npos) ExpectContains(err, "'w'");
  }
}

TEST(SafetensorsCorruptTest, FlippedHeaderBytesNeverCrash) {
  // Every single-byte corruption of the header either still parses to a consistent file or
  // throws foresight::Error; under ASan this also proves no out-of-bounds read.
  const auto good = ValidFile();
  const std::string path = TempPath("flip.safetensors");
  int errors = 0;
  for (size_t i = 0; i < 8 + 140 && i < good.size(); ++i) {
    for (std::uint8_t v : {std::uint8_t{'9'}, std::uint8_t{'"'}, std::uint8_t{0xff}}) {
      auto bytes = good;
      if (bytes[i] == v) continue;
      bytes[i] = v;
      WriteBytes(path, bytes);
      try {
        const SafetensorsFile f = SafetensorsFile::Open(path);
        for (const TensorInfo& t : f.tensors()) {
          ASSERT_LE(8 + f.header_bytes() + t.end, f.file_bytes());
        }
      } catch (const Error& e) {
        ++errors;
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      }
    }
  }
  EXPECT_GT(errors, 100);
}

}  // namespace
}  // namespace foresight::weights
