# naoxcs_add_library(NAME SOURCES file... [PUBLIC dep...] [PRIVATE dep...])
#
# The static library naoxcs_NAME and its alias naoxcs::NAME, with the tree's root on its include
# path (headers are included as "layer/file.hpp") and the project's warnings as errors.
function(naoxcs_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;PUBLIC;PRIVATE")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "naoxcs_add_library(${name}): unexpected ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  add_library(naoxcs_${name} STATIC ${ARG_SOURCES})
  add_library(naoxcs::${name} ALIAS naoxcs_${name})
  target_include_directories(naoxcs_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(naoxcs_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} naoxcs_warnings)
endfunction()
