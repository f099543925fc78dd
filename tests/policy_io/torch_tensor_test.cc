#include "policy/weights/torch_tensor.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "policy/weights/safetensors_file.h"
#include "tests/policy_io/test_util.h"

namespace foresight::weights {
namespace {

using testing_util::ErrorOf;
using testing_util::ReadBytes;
using testing_util::TempPath;
using testing_util::WriteBytes;

// Bit-level equality (NaN payloads included).
bool SameBits(const torch::Tensor& a, const torch::Tensor& b) {
  if (a.scalar_type() != b.scalar_type() || a.sizes() != b.sizes()) return false;
  const auto ac = a.contiguous(), bc = b.contiguous();
  return std::memcmp(ac.data_ptr(), bc.data_ptr(), ac.nbytes()) == 0;
}

TensorMap OpenOne(const std::string& path) { return TensorMap::Open(path); }

TEST(TorchTensorTest, RoundTripFloatDtypesBitExact) {
  torch::manual_seed(3);
  std::vector<std::pair<std::string, torch::Tensor>> tensors;
  for (auto type : {torch::kFloat32, torch::kBFloat16, torch::kFloat16, torch::kFloat64}) {
    auto t = torch::randn({7, 3}).to(type);
    t[0][0] = std::numeric_limits<float>::quiet_NaN();
    t[1][1] = -std::numeric_limits<float>::infinity();
    t[2][2] = -0.0;
    tensors.emplace_back(c10::toString(type), t);
  }
  tensors.emplace_back("i64", torch::arange(-5, 5, torch::kInt64));
  tensors.emplace_back("i32", torch::arange(-5, 5, torch::kInt32));
  tensors.emplace_back("u8", torch::arange(0, 250, 7).to(torch::kUInt8));
  tensors.emplace_back("bool", torch::tensor({true, false, true}));
  tensors.emplace_back("noncontig", torch::randn({4, 6}).t());
  const std::string path = TempPath("torch_dtypes.safetensors");
  WriteTorchSafetensors(path, tensors, {{"note", "x"}});
  const TensorMap map = OpenOne(path);
  for (const auto& [name, t] : tensors) {
    const torch::Tensor back = ReadTensor(map.Find(name));
    EXPECT_TRUE(SameBits(back, t)) << name;
  }
}

TEST(TorchTensorTest, CastOnWriteAndConvertOnCopy) {
  torch::manual_seed(4);
  const auto t = torch::randn({5, 4});
  const std::string path = TempPath("cast.safetensors");
  WriteTorchSafetensors(path, {{"w", t}, {"ids", torch::arange(3)}}, {}, DType::kBF16);
  const TensorMap map = OpenOne(path);
  EXPECT_EQ(map.Find("w").info->dtype, DType::kBF16);
  EXPECT_EQ(map.Find("ids").info->dtype, DType::kI64);  // integers are never cast
  EXPECT_TRUE(SameBits(ReadTensor(map.Find("w")), t.to(torch::kBFloat16)));
  auto dest = torch::zeros({5, 4});
  CopyTensorInto(map.Find("w"), dest);
  EXPECT_TRUE(SameBits(dest, t.to(torch::kBFloat16).to(torch::kFloat32)));
  auto wrong = torch::zeros({4, 5});
  EXPECT_NE(ErrorOf([&] { CopyTensorInto(map.Find("w"), wrong); }).find("'w'"), std::string::npos);
}

TEST(TorchTensorTest, MisalignedDataIsCopiedNotMisread) {
  // A header of odd length puts the F32 data at an odd address inside the mapping.
  const std::vector<float> v = {1.5f, -2.25f, 3.0f};
  std::string header = R"({"x":{"dtype":"F32","shape":[3],"data_offsets":[0,12]}})";
  while ((8 + header.size()) % 4 != 1) header += ' ';
  std::vector<std::uint8_t> bytes(8);
  bytes[0] = static_cast<std::uint8_t>(header.size());
  bytes.insert(bytes.end(), header.begin(), header.end());
  const auto* raw = reinterpret_cast<const std::uint8_t*>(v.data());
  bytes.insert(bytes.end(), raw, raw + 12);
  const std::string path = TempPath("misaligned.safetensors");
  WriteBytes(path, bytes);
  const TensorMap map = OpenOne(path);
  ASSERT_NE(reinterpret_cast<std::uintptr_t>(map.Find("x").file->Data(*map.Find("x").info)) % 4,
            0u);
  EXPECT_TRUE(torch::equal(ReadTensor(map.Find("x")), torch::tensor({1.5f, -2.25f, 3.0f})));
}

TEST(TorchTensorTest, BoolBytesOtherThanZeroOneAreRejected) {
  const std::uint8_t b[3] = {0, 1, 7};
  const std::string path = TempPath("bad_bool.safetensors");
  WriteSafetensors(path, {BufferSource("mask", DType::kBool, {3}, b)});
  const TensorMap map = OpenOne(path);
  const std::string err = ErrorOf([&] { ReadTensor(map.Find("mask")); });
  EXPECT_NE(err.find("'mask'"), std::string::npos) << err;
  EXPECT_NE(err.find(path), std::string::npos) << err;
}

}  // namespace
}  // namespace foresight::weights
