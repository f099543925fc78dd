# Sourced by the run scripts: runtime settings that must be in the environment before libraries
# load (see README "Performance settings").
# libgomp spin-waiting makes 2 OpenMP threads slower than 1 on small machines.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
# glibc's mmap/munmap churn on large temporaries slows libtorch on CPU ~3x.
export GLIBC_TUNABLES="${GLIBC_TUNABLES:-glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=536870912}"
# llvmpipe (OSMesa) otherwise starts a render thread per core in every environment process.
export LP_NUM_THREADS="${LP_NUM_THREADS:-1}"
# Debian 12's OpenBLAS (0.3.21) predates its AMD Zen 4 support and picks the AVX2 Haswell
# kernels there; its AVX-512 (SkylakeX) kernels make one small-model inference 1.3x faster on the
# dev VM (results/perf/harness.md). Set only where the kernel reports the four AVX-512 subsets
# those kernels use (they would fault elsewhere), and never over an explicit setting: the dev VM's
# environment pins OPENBLAS_CORETYPE=Haswell. The kernel changes rounding, so it is recorded in
# every run's machine line.
if [ -z "${OPENBLAS_CORETYPE:-}" ] &&
  grep -q -m1 -E '^flags.* avx512f( |$)' /proc/cpuinfo 2>/dev/null &&
  grep -m1 '^flags' /proc/cpuinfo | grep -q ' avx512bw' &&
  grep -m1 '^flags' /proc/cpuinfo | grep -q ' avx512dq' &&
  grep -m1 '^flags' /proc/cpuinfo | grep -q ' avx512vl'; then
  export OPENBLAS_CORETYPE=SKYLAKEX
fi
