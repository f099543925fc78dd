// A process-wide cache of MuJoCo's large allocations.
//
// Every mjData of our scenes holds an njmax^2 constraint buffer (njmax = 4000 for the stacked
// ring objects: 128 MB, sim/scene_xml.cc). glibc hands blocks that large straight to mmap, so
// each scene compile and each mjData paid 32k fresh page faults, and in this VM a fault costs
// ~20 us: ~0.6 s per mjData, a fifth of a sweep's CPU. The cache keeps freed blocks of at
// least kMinCachedBytes mapped and hands them back to the next request of similar size.
// MuJoCo zeroes what it allocates (mj_resetData), so reuse does not change any result.
#ifndef FORESIGHT_SIM_MUJOCO_BLOCK_CACHE_H_
#define FORESIGHT_SIM_MUJOCO_BLOCK_CACHE_H_

#include <cstddef>
#include <cstdint>

namespace foresight::sim {

struct MujocoBlockCacheStats {
  std::int64_t large_allocations = 0;  // requests of >= kMinCachedBytes
  std::int64_t reused = 0;             // of those, served from the cache
  std::size_t cached_bytes = 0;        // held now, free for reuse
};

inline constexpr std::size_t kMinCachedBytes = std::size_t{4} << 20;
// Held at most (free blocks only); beyond it freed blocks go back to the system.
inline constexpr std::size_t kMaxCachedBytes = std::size_t{1} << 30;

// Sets mju_user_malloc / mju_user_free. Called only from InstallMujocoHandlers(), inside its
// call_once, before the first model is compiled: use that.
void InstallMujocoBlockCache();

MujocoBlockCacheStats GetMujocoBlockCacheStats();

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_MUJOCO_BLOCK_CACHE_H_
