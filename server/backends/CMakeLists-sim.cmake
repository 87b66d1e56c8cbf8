# naoxcs_sim_backend — the `sim` RobotBackend over naoxcs::sim (included by server/CMakeLists.txt).
find_package(OpenCV 4 REQUIRED COMPONENTS imgcodecs)
add_library(naoxcs_sim_backend STATIC ${CMAKE_CURRENT_LIST_DIR}/sim_backend.cpp)
add_library(naoxcs::sim_backend ALIAS naoxcs_sim_backend)
target_link_libraries(naoxcs_sim_backend PUBLIC naoxcs::sim naoxcs::core
  PRIVATE opencv_imgcodecs naoxcs_warnings)
