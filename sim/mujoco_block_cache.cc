#include "sim/mujoco_block_cache.h"

#include <mujoco/mujoco.h>

#include <cstdlib>
#include <map>
#include <mutex>
#include <unordered_map>

namespace foresight::sim {
namespace {

// MuJoCo lays out mjModel/mjData arrays at 64-byte boundaries computed from a 64-aligned
// buffer start (its own allocator's), so every block, small ones included, must be 64-aligned.
constexpr std::size_t kAlign = 64;

void* AlignedMalloc(std::size_t size) {
  return std::aligned_alloc(kAlign, (size + kAlign - 1) / kAlign * kAlign);
}
// A cached block serves a request up to this factor smaller, so a scene's buffers (sizes
// differ by a few kB between tasks) find each other without holding much slack.
constexpr double kMaxSlack = 1.25;

struct Cache {
  std::mutex mu;
  std::unordered_map<void*, std::size_t> live;    // large blocks in use -> size
  std::multimap<std::size_t, void*> free_blocks;  // size -> block
  MujocoBlockCacheStats stats;
};

Cache& TheCache() {
  static Cache* cache = new Cache();  // never destroyed: MuJoCo may free after static exit
  return *cache;
}

void* CachedMalloc(std::size_t size) {
  if (size < kMinCachedBytes) return AlignedMalloc(size);
  Cache& c = TheCache();
  std::lock_guard<std::mutex> lock(c.mu);
  ++c.stats.large_allocations;
  auto it = c.free_blocks.lower_bound(size);
  if (it != c.free_blocks.end() && static_cast<double>(it->first) <= kMaxSlack * size) {
    void* p = it->second;
    c.live[p] = it->first;
    c.stats.cached_bytes -= it->first;
    c.free_blocks.erase(it);
    ++c.stats.reused;
    return p;
  }
  void* p = AlignedMalloc(size);
  if (p != nullptr) c.live[p] = size;
  return p;
}

void CachedFree(void* p) {
  if (p == nullptr) return;
  Cache& c = TheCache();
  {
    std::lock_guard<std::mutex> lock(c.mu);
    auto it = c.live.find(p);
    if (it != c.live.end()) {
      const std::size_t size = it->second;
      c.live.erase(it);
      if (c.stats.cached_bytes + size <= kMaxCachedBytes) {
        c.free_blocks.emplace(size, p);
        c.stats.cached_bytes += size;
        return;
      }
    }
  }
  std::free(p);
}

}  // namespace

void InstallMujocoBlockCache() {
  mju_user_malloc = &CachedMalloc;
  mju_user_free = &CachedFree;
}

MujocoBlockCacheStats GetMujocoBlockCacheStats() {
  Cache& c = TheCache();
  std::lock_guard<std::mutex> lock(c.mu);
  return c.stats;
}

}  // namespace foresight::sim
