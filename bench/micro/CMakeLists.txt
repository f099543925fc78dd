# Google Benchmark micro-benchmarks (only with FORESIGHT_BUILD_BENCH). Run with
# `source scripts/env.sh` first (LP_NUM_THREADS=1: one llvmpipe thread per GL context).
if(FORESIGHT_BUILD_BENCH)
  add_executable(sim_bench sim_bench.cc)
  target_link_libraries(sim_bench PRIVATE foresight_sim benchmark::benchmark Threads::Threads)
  foresight_target_defaults(sim_bench)
endif()
