# The client side: the learning controller and the experiment runner on top of it.
foreach(dir controller experiment)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
