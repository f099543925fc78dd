#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "policy/weights/safetensors_file.h"
#include "policy/weights/safetensors_writer.h"
#include "policy/weights/tensor_map.h"
#include "tests/policy_io/test_util.h"

namespace foresight::weights {
namespace {

using testing_util::ReadBytes;
using testing_util::TempPath;

// Deterministic bytes, including every bit pattern (NaN/inf encodings for the float dtypes).
std::vector<std::uint8_t> Pattern(size_t n, int seed) {
  std::vector<std::uint8_t> b(n);
  std::uint32_t x = 2463534242u + seed;
  for (auto& v : b) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    v = static_cast<std::uint8_t>(x);
  }
  return b;
}

std::vector<std::uint8_t> BoolPattern(size_t n) {
  std::vector<std::uint8_t> b(n);
  for (size_t i = 0; i < n; ++i) b[i] = (i * 7 + 3) % 3 == 0;
  return b;
}

TEST(SafetensorsTest, RoundTripEveryDtypeBitExact) {
  const DType all[] = {DType::kF64, DType::kF32, DType::kF16, DType::kBF16, DType::kI64,
                       DType::kI32, DType::kI16, DType::kI8,  DType::kU8,   DType::kBool};
  std::vector<std::vector<std::uint8_t>> data;
  std::vector<TensorSource> sources;
  int seed = 0;
  for (DType d : all) {
    const std::vector<std::int64_t> shape = {3, 5, 2};
    const size_t n = 30 * DTypeSize(d);
    data.push_back(d == DType::kBool ? BoolPattern(n) : Pattern(n, seed++));
    sources.push_back(BufferSource(StrCat("t.", DTypeName(d)), d, shape, data.back().data()));
  }
  // Scalars and empty tensors are legal too.
  const float scalar = 1.5f;
  sources.push_back(BufferSource("scalar", DType::kF32, {}, &scalar));
  sources.push_back(BufferSource("empty", DType::kBF16, {0, 4}, nullptr));
  const std::map<std::string, std::string> meta = {{"config", "model:\n  width: 256\n"},
                                                   {"provenance", "git abc123, seed 7"}};
  const std::string path = TempPath("all_dtypes.safetensors");
  WriteSafetensors(path, sources, meta);

  const SafetensorsFile f = SafetensorsFile::Open(path);
  EXPECT_EQ(f.metadata(), meta);
  EXPECT_EQ(f.header_bytes() % 8, 0u);
  ASSERT_EQ(f.tensors().size(), sources.size());
  for (size_t i = 0; i < std::size(all); ++i) {
    const TensorInfo& t = f.Get(StrCat("t.", DTypeName(all[i])));
    EXPECT_EQ(t.dtype, all[i]);
    EXPECT_EQ(t.shape, (std::vector<std::int64_t>{3, 5, 2}));
    ASSERT_EQ(t.nbytes(), data[i].size());
    EXPECT_EQ(std::memcmp(f.Data(t), data[i].data(), t.nbytes()), 0) << DTypeName(all[i]);
  }
  const TensorInfo& s = f.Get("scalar");
  EXPECT_TRUE(s.shape.empty());
  EXPECT_EQ(s.numel(), 1);
  float back = 0;
  std::memcpy(&back, f.Data(s), 4);
  EXPECT_EQ(back, 1.5f);
  EXPECT_EQ(f.Get("empty").nbytes(), 0u);
  EXPECT_EQ(f.Find("nope"), nullptr);
  EXPECT_NE(testing_util::ErrorOf([&] { f.Get("nope"); }).find(path), std::string::npos);
}

TEST(SafetensorsTest, WriteIsDeterministicAndStreamsInPieces) {
  const auto a = Pattern(64, 1);
  TensorSource chunked{"x", DType::kF32, {4, 4}, [&](const ByteSink& sink) {
                         sink(a.data(), 10);
                         sink(a.data() + 10, 54);
                       }};
  const std::string p1 = TempPath("stream1.safetensors"), p2 = TempPath("stream2.safetensors");
  WriteSafetensors(p1, {chunked}, {{"k", "v"}});
  WriteSafetensors(p2, {BufferSource("x", DType::kF32, {4, 4}, a.data())}, {{"k", "v"}});
  EXPECT_EQ(ReadBytes(p1), ReadBytes(p2));
}

TEST(SafetensorsTest, WriterRejectsBadInput) {
  const auto a = Pattern(16, 2);
  const std::string p = TempPath("bad_write.safetensors");
  auto dup = [&] {
    WriteSafetensors(p, {BufferSource("x", DType::kF32, {4}, a.data()),
                         BufferSource("x", DType::kF32, {4}, a.data())});
  };
  EXPECT_NE(testing_util::ErrorOf(dup).find("'x' given twice"), std::string::npos);
  TensorSource short_src{"y", DType::kF32, {4}, [&](const ByteSink& s) { s(a.data(), 8); }};
  EXPECT_NE(testing_util::ErrorOf([&] { WriteSafetensors(p, {short_src}); }).find("8 of its 16"),
            std::string::npos);
  EXPECT_FALSE(std::ifstream(p).good());  // nothing left under the final name
  EXPECT_NE(testing_util::ErrorOf([&] {
              WriteSafetensors(p, {BufferSource("bad\xff", DType::kF32, {4}, a.data())});
            }).find("UTF-8"),
            std::string::npos);
  EXPECT_FALSE(std::ifstream(p + ".tmp").good());
  EXPECT_NE(testing_util::ErrorOf([&] {
              WriteSafetensors("/nonexistent_dir/x.safetensors",
                               {BufferSource("x", DType::kF32, {4}, a.data())});
            }).find("/nonexistent_dir/x.safetensors"),
            std::string::npos);
}

TEST(SafetensorsTest, ShardedIndexOpensAllShards) {
  const auto a = Pattern(16, 3), b = Pattern(8, 4);
  const std::string dir = TempPath("sharded");
  std::filesystem::create_directories(dir);
  WriteSafetensors(dir + "/model-00001-of-00002.safetensors",
                   {BufferSource("a", DType::kF32, {4}, a.data())}, {{"format", "pt"}});
  WriteSafetensors(dir + "/model-00002-of-00002.safetensors",
                   {BufferSource("b", DType::kBF16, {4}, b.data())});
  std::ofstream(dir + "/model.safetensors.index.json")
      << R"({"metadata": {}, "weight_map": {"a": "model-00001-of-00002.safetensors",
             "b": "model-00002-of-00002.safetensors"}})";
  const TensorMap map = TensorMap::Open(dir);
  EXPECT_EQ(map.Names(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(map.Find("b").info->dtype, DType::kBF16);
  EXPECT_EQ(std::memcmp(map.Find("b").file->Data(*map.Find("b").info), b.data(), 8), 0);
  EXPECT_EQ(map.metadata().at("format"), "pt");

  std::ofstream(dir + "/bad.index.json")
      << R"({"weight_map": {"a": "model-00002-of-00002.safetensors"}})";
  const std::string err = testing_util::ErrorOf([&] { TensorMap::Open(dir + "/bad.index.json"); });
  EXPECT_NE(err.find("places 'a'"), std::string::npos) << err;
}

}  // namespace
}  // namespace foresight::weights
