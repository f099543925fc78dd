// The MuJoCo large-block cache (sim/mujoco_block_cache.h): freed large blocks come back to the
// next request of similar size; small ones are not cached, and blocks of very different size
// are not handed out. (That reuse leaves results unchanged is checked by the determinism tests:
// expert_determinism and runner run episodes twice in one process.)
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdint>

#include "sim/mujoco_block_cache.h"
#include "sim/mujoco_errors.h"

namespace foresight::sim {
namespace {

TEST(MujocoBlockCache, ReusesAFreedLargeBlockForTheNextSimilarRequest) {
  InstallMujocoHandlers();  // installs the cache as well
  const std::size_t size = kMinCachedBytes * 3;
  const MujocoBlockCacheStats before = GetMujocoBlockCacheStats();
  void* a = mju_malloc(size);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a) % 64, 0u);
  mju_free(a);
  void* b = mju_malloc(size - 4096);  // a few kB smaller: another scene's buffer
  EXPECT_EQ(b, a);
  const MujocoBlockCacheStats after = GetMujocoBlockCacheStats();
  EXPECT_EQ(after.large_allocations - before.large_allocations, 2);
  EXPECT_EQ(after.reused - before.reused, 1);
  mju_free(b);
}

TEST(MujocoBlockCache, DoesNotServeARequestFarSmallerOrLargerThanTheBlock) {
  InstallMujocoHandlers();
  const std::size_t size = kMinCachedBytes * 8;
  void* a = mju_malloc(size);
  ASSERT_NE(a, nullptr);
  mju_free(a);
  const MujocoBlockCacheStats before = GetMujocoBlockCacheStats();
  void* half = mju_malloc(size / 2);  // would waste half the block
  void* twice = mju_malloc(size * 2);
  EXPECT_NE(half, a);
  EXPECT_NE(twice, a);
  EXPECT_EQ(GetMujocoBlockCacheStats().reused, before.reused);
  mju_free(half);
  mju_free(twice);
}

TEST(MujocoBlockCache, SmallBlocksAreAlignedAndNotCached) {
  InstallMujocoHandlers();
  const MujocoBlockCacheStats before = GetMujocoBlockCacheStats();
  void* p = mju_malloc(1000);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 64, 0u);
  mju_free(p);
  EXPECT_EQ(GetMujocoBlockCacheStats().large_allocations, before.large_allocations);
}

}  // namespace
}  // namespace foresight::sim
