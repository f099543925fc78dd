# Compiler settings shared by every foresight target.

# foresight_target_defaults(<target>): warnings as errors in our own code only.
function(foresight_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  target_compile_definitions(${target} PRIVATE
    FORESIGHT_SOURCE_DIR="${FORESIGHT_SOURCE_DIR}")
endfunction()

if(FORESIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# foresight_app_library(<target>): the `foresight` CLI links <target>.
function(foresight_app_library target)
  set_property(GLOBAL APPEND PROPERTY FORESIGHT_APP_LIBS ${target})
endfunction()

# foresight_protobuf_first(<target>): for executables linking both libtorch and Debian's
# libsentencepiece. libsentencepiece exports copies of protobuf 3.14 internals; loaded before
# libprotobuf (which libtorch's onnx_proto needs), protobuf's static init resolves into them and
# crashes before main(). Loading libprotobuf first avoids the crash, at the price that
# SentencePiece's own version check then fails at use: in such binaries the SentencePiece
# tokenizer throws (a known limitation; torch-free binaries are unaffected).
function(foresight_protobuf_first target)
  find_library(FORESIGHT_PROTOBUF_LIB NAMES protobuf)
  if(FORESIGHT_PROTOBUF_LIB AND FORESIGHT_WITH_TORCH)
    target_link_libraries(${target} PRIVATE "-Wl,--push-state,--no-as-needed"
                          ${FORESIGHT_PROTOBUF_LIB} "-Wl,--pop-state")
  endif()
endfunction()
