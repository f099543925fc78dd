// CPU thread count for libtorch inference and training, in one call.
#ifndef FORESIGHT_POLICY_ENGINE_CPU_THREADS_H_
#define FORESIGHT_POLICY_ENGINE_CPU_THREADS_H_

namespace foresight::engine {

// Sets libtorch's intra-op threads and the BLAS library's own pool to `threads` (>= 1).
// Debian's libtorch 1.13 calls OpenBLAS (pthreads build), whose pool is sized to every core
// and is not resized by torch::set_num_threads; its idle workers spin in sched_yield, which on
// the 2-core machine took ~30% of a sweep's CPU when two episode workers each ran a model.
void SetCpuThreads(int threads);

}  // namespace foresight::engine

#endif  // FORESIGHT_POLICY_ENGINE_CPU_THREADS_H_
