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
