# keyanim_viewer: the only target with GLFW, glad, GLM and Dear ImGui.
include(${PROJECT_SOURCE_DIR}/cmake/glad.cmake)
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

file(GLOB_RECURSE KEYANIM_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(keyanim_viewer STATIC ${KEYANIM_VIEWER_SOURCES})
add_library(keyanim::viewer ALIAS keyanim_viewer)
target_include_directories(keyanim_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(keyanim_viewer
  PUBLIC keyanim_core
  PRIVATE keyanim_exporter keyanim_glad glfw glm::glm PkgConfig::IMGUI keyanim_warnings)
