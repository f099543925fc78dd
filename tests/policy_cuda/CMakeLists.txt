if(NOT FORESIGHT_WITH_TORCH)
  return()
endif()
# Device/dtype tests: bf16 vs fp32 on the CPU here; CUDA vs CPU agreement (skips without CUDA,
# runs on the GPU machine via scripts/gpu/model_check.sh).
foresight_add_test(policy_device_test SOURCES device_test.cc LIBS foresight_pi05)
