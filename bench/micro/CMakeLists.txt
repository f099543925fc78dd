# Google Benchmark micro-benchmarks (only with FORESIGHT_BUILD_BENCH). Run with
# `source scripts/env.sh` first (LP_NUM_THREADS=1: one llvmpipe thread per GL context).
if(FORESIGHT_BUILD_BENCH)
  add_executable(sim_bench sim_bench.cc)
  target_link_libraries(sim_bench PRIVATE foresight_sim benchmark::benchmark Threads::Threads)
  foresight_target_defaults(sim_bench)
  if(FORESIGHT_WITH_TORCH)
    # Engine paths per stage (policy/engine); CUDA-event timing on a CUDA build.
    add_executable(engine_bench engine_bench.cc)
    target_link_libraries(engine_bench PRIVATE foresight_pi05 benchmark::benchmark)
    foresight_target_defaults(engine_bench)
    # One data worker's batches per second (policy/train/batch_maker.h).
    add_executable(train_data_bench train_data_bench.cc)
    target_link_libraries(train_data_bench PRIVATE foresight_train benchmark::benchmark)
    foresight_target_defaults(train_data_bench)
    foresight_protobuf_first(train_data_bench)
    # Training samples/s by optimizer and batch size (policy/train/optimizer.h).
    add_executable(train_step_bench train_step_bench.cc)
    target_link_libraries(train_step_bench PRIVATE foresight_train benchmark::benchmark)
    foresight_target_defaults(train_step_bench)
    foresight_protobuf_first(train_step_bench)
  endif()
endif()
