# Client libraries, in dependency order; a folder joins the build once it has a CMakeLists.txt.
foreach(dir link controller experiment console)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
