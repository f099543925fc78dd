# Sourced by the run scripts: runtime settings that must be in the environment before libraries
# load (see README "Performance settings").
# libgomp spin-waiting makes 2 OpenMP threads slower than 1 on small machines.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
# glibc's mmap/munmap churn on large temporaries slows libtorch on CPU ~3x.
export GLIBC_TUNABLES="${GLIBC_TUNABLES:-glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=536870912}"
# llvmpipe (OSMesa) otherwise starts a render thread per core in every environment process.
export LP_NUM_THREADS="${LP_NUM_THREADS:-1}"
