# The windowed viewer, a host above the plugin (like `keyanim`, it loads
# libkeyanim_plugin.so and runs registry commands in its console):
#   keyanim_viewer  STATIC  the GLFW + Dear ImGui window, its console, playback
#                           and the `view` command (src/view_command.cc), which
#                           this host registers itself: the plugin has no GL.
#   keyanim-view    the executable, built beside `keyanim`; `keyanim view ...`
#                   runs it (plugin/cli/view_forward.cc), so `keyanim` itself
#                   never loads GLFW.
# The shaded drawing reuses keyanim_gl's shaders and rig buffers (gl/).
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

file(GLOB KEYANIM_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(keyanim_viewer STATIC ${KEYANIM_VIEWER_SOURCES})
add_library(keyanim::viewer ALIAS keyanim_viewer)
target_include_directories(keyanim_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(keyanim_viewer
  PUBLIC keyanim_plugin_api keyanim_core
  PRIVATE keyanim_gl keyanim_exporter keyanim_app nlohmann_json::nlohmann_json glfw glm::glm
          PkgConfig::IMGUI keyanim_warnings)

# The argv form of `view` is built from its Syntax by the batch host's bridge,
# so `keyanim view --help` and its parse are the same as every other command's.
add_executable(keyanim-view ${CMAKE_CURRENT_SOURCE_DIR}/host/main.cc
               ${PROJECT_SOURCE_DIR}/plugin/cli/argv_bridge.cc)
target_include_directories(keyanim-view PRIVATE ${PROJECT_SOURCE_DIR}/plugin/cli)
target_link_libraries(keyanim-view PRIVATE keyanim_viewer keyanim_plugin_api CLI11::CLI11
                      keyanim_warnings)
set_target_properties(keyanim-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(keyanim-view keyanim_plugin)
# Building `keyanim` builds the program its `view` runs.
add_dependencies(keyanim keyanim-view)
