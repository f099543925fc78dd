# foresight_add_subdirs(): add_subdirectory() for every direct child folder holding a
# CMakeLists.txt, so a new plug-in folder needs no edit to its parent's CMakeLists.txt.
function(foresight_add_subdirs)
  file(GLOB _children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT _children)
  foreach(_d ${_children})
    if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
      add_subdirectory(${_d})
    endif()
  endforeach()
endfunction()
