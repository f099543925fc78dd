#include "policy/engine/cpu_threads.h"

#include <dlfcn.h>
#include <torch/torch.h>

namespace foresight::engine {
namespace {

// Looked up at run time so the build does not depend on which BLAS the alternatives system
// picked (netlib, OpenBLAS pthreads or OpenMP): only OpenBLAS exports this symbol.
using SetBlasThreadsFn = void (*)(int);

SetBlasThreadsFn FindOpenBlasSetter() {
  static const SetBlasThreadsFn fn =
      reinterpret_cast<SetBlasThreadsFn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  return fn;
}

}  // namespace

void SetCpuThreads(int threads) {
  if (threads < 1) threads = 1;
  if (torch::get_num_threads() != threads) torch::set_num_threads(threads);
  if (SetBlasThreadsFn fn = FindOpenBlasSetter()) fn(threads);
}

}  // namespace foresight::engine
