# keyanim_plugin: the commands (one implementation each, shared by every host)
# and the `keyanim` batch host that parses argv with CLI11 into them.
file(GLOB_RECURSE KEYANIM_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(keyanim_plugin STATIC ${KEYANIM_PLUGIN_SOURCES})
add_library(keyanim::plugin ALIAS keyanim_plugin)
target_include_directories(keyanim_plugin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(keyanim_plugin
  PUBLIC keyanim_core keyanim_exporter
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt keyanim_warnings)
if(TARGET keyanim_viewer)
  target_link_libraries(keyanim_plugin PUBLIC keyanim_viewer)
  target_compile_definitions(keyanim_plugin PUBLIC KEYANIM_HAVE_VIEWER=1)
endif()

file(GLOB KEYANIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(keyanim ${KEYANIM_CLI_SOURCES})
target_link_libraries(keyanim PRIVATE keyanim_plugin CLI11::CLI11 nlohmann_json::nlohmann_json
                      fmt::fmt keyanim_warnings)
set_target_properties(keyanim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
