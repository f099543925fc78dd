# Policy IO: safetensors, checkpoint layouts, tokenizers, preprocessing.
# The torch-free parts are tested without linking libtorch (0.7 s startup per binary).
foresight_add_test(policy_io_test
  SOURCES safetensors_test.cc safetensors_corrupt_test.cc layout_test.cc preprocess_test.cc
          text_test.cc
  LIBS foresight_weights_core foresight_text foresight_preprocess)

if(FORESIGHT_WITH_TORCH)
  foresight_add_test(policy_io_torch_test
    SOURCES torch_tensor_test.cc module_loader_test.cc
    LIBS foresight_weights)
endif()

if(FORESIGHT_WITH_TORCH)
  foresight_add_test(policy_io_memory_test
    SOURCES loader_memory_test.cc
    LIBS foresight_weights
    LABELS slow)
endif()
