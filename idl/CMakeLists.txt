find_package(CycloneDDS REQUIRED)

# naoxcs_idl_library(NAME IDL): the C types idlc generates from IDL, compiled into the static
# library naoxcs_NAME (alias naoxcs::NAME) with the generated header on its include path.
function(naoxcs_idl_library name idl)
  get_filename_component(stem ${idl} NAME_WE)
  idlc_generate(TARGET naoxcs_${name}_generated FILES ${idl} DEFAULT_EXTENSIBILITY final)
  add_library(naoxcs_${name} STATIC ${CMAKE_CURRENT_BINARY_DIR}/${stem}.c)
  add_library(naoxcs::${name} ALIAS naoxcs_${name})
  add_dependencies(naoxcs_${name} naoxcs_${name}_generated_generate)
  target_include_directories(naoxcs_${name} PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(naoxcs_${name} PUBLIC CycloneDDS::ddsc)
  set_target_properties(naoxcs_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# naoxcs::idl — the topic types.
naoxcs_idl_library(idl naoxcs_topics.idl)

# naoxcs::ros2_idl — copies of the ROS 2 types naoqi_driver publishes and subscribes, for the
# naoqi-ros2 backend.
naoxcs_idl_library(ros2_idl ros2_naoqi.idl)
