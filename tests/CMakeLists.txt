# Tests mirror the source tree: every folder tests/<module>[/<sub>] holding
# *_test.cc files becomes one GoogleTest binary (<module>_<sub>_tests), so a
# module's tests build and fail on their own. Command-line behaviour is tested
# through ctest on the real `keyanim` binary (tests/cli/*.cmake).
find_package(GTest REQUIRED)
include(GoogleTest)

set(KEYANIM_TEST_TMP_DIR ${CMAKE_BINARY_DIR}/test_tmp)
file(MAKE_DIRECTORY ${KEYANIM_TEST_TMP_DIR})

# What a test folder links: the module it tests and what that module stands
# on, never a layer above it, so a core test cannot lean on the plugin.
#   core/...        keyanim_video_impl: core with its video pipeline linked
#                   in, not loaded (+ OpenCV and core/src: white-box tests of
#                   the private video building blocks and their adapters)
#   core/video_module  keyanim_core: the loader of the video module
#   exporter/...    keyanim_exporter (+ Assimp, to read written files back)
#   integration     core algorithms on real rigs and on `keyanim run`'s
#                   output: keyanim_exporter reads the rigs
#   app/...         keyanim_app
#   plugin/api      keyanim_plugin_api
#   plugin/...      keyanim_commands
#   gl/...          keyanim_gl (+ keyanim_exporter: the renderer is checked
#                   on real rigs against their rendered clips' masks)
#   fuzz            the readers the fuzz targets feed (plugin API's parsers,
#                   exporter's rig import, core's files): their kept inputs
#   viewer/...      keyanim_viewer (a host: above the plugin's commands)
# A module whose target is not built (no viewer, or a target another branch
# creates) is skipped by `if(TARGET ...)` in keyanim_link_test_module.
function(keyanim_link_test_module target rel)
  set(core_libs keyanim_core nlohmann_json::nlohmann_json)
  if(rel MATCHES "^core/video_module(/|$)")
    set(libs ${core_libs})
  elseif(rel MATCHES "^core(/|$)")
    set(libs keyanim_video_impl nlohmann_json::nlohmann_json ${OpenCV_LIBS})
  elseif(rel MATCHES "^exporter(/|$)")
    set(libs keyanim_exporter ${core_libs} assimp::assimp)
  elseif(rel MATCHES "^integration(/|$)")
    set(libs keyanim_exporter ${core_libs})
  elseif(rel MATCHES "^app(/|$)")
    set(libs keyanim_app keyanim_exporter ${core_libs})
  elseif(rel MATCHES "^plugin/api(/|$)")
    set(libs keyanim_plugin_api ${core_libs})
  elseif(rel MATCHES "^plugin(/|$)")
    set(libs keyanim_commands keyanim_exporter ${core_libs})
  elseif(rel MATCHES "^fuzz(/|$)")
    set(libs keyanim_plugin_api keyanim_exporter ${core_libs})
  elseif(rel MATCHES "^gl(/|$)")
    set(libs keyanim_gl keyanim_exporter ${core_libs})
  elseif(rel MATCHES "^viewer(/|$)")
    set(libs keyanim_viewer keyanim_gl keyanim_commands keyanim_exporter ${core_libs})
  else()
    message(FATAL_ERROR "tests/${rel}: no module to link (add it to keyanim_link_test_module)")
  endif()
  foreach(lib ${libs})
    if(TARGET ${lib} OR NOT lib MATCHES "^keyanim_")
      target_link_libraries(${target} PRIVATE ${lib})
    endif()
  endforeach()
endfunction()

file(GLOB_RECURSE _test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
set(_test_dirs "")
foreach(f ${_test_files})
  get_filename_component(d ${f} DIRECTORY)
  list(APPEND _test_dirs ${d})
endforeach()
list(REMOVE_DUPLICATES _test_dirs)
list(SORT _test_dirs)

foreach(d ${_test_dirs})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${d})
  string(REPLACE "/" "_" name ${rel})
  if(name STREQUAL "viewer" AND NOT TARGET keyanim_viewer)
    continue()  # -DKEYANIM_BUILD_VIEWER=OFF
  endif()
  set(target ${name}_tests)
  file(GLOB srcs CONFIGURE_DEPENDS ${d}/*_test.cc ${d}/*_support.cc)
  if(rel STREQUAL "integration")
    # The loop on a real clip reuses core/cycles' exact-mask silhouettes.
    file(GLOB _cycles_support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/cycles/*_support.cc)
    list(APPEND srcs ${_cycles_support})
    set(_extra_includes ${CMAKE_CURRENT_SOURCE_DIR}/core/cycles)
  else()
    set(_extra_includes "")
  endif()
  add_executable(${target} ${srcs})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support
                             ${_extra_includes})
  if(rel MATCHES "^core(/|$)")
    # core/src: white-box tests of a module's private building blocks
    # (video/background/pan_mosaic.h, ...).
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
  elseif(rel STREQUAL "exporter")
    # exporter/src: the bounded import's wire format (rig_wire.h).
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/exporter/src)
  elseif(rel MATCHES "^plugin(/|$)")
    # plugin/src: the adapters' private building blocks (commands/options_binder.h).
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/plugin/src)
  endif()
  keyanim_link_test_module(${target} ${rel})
  if(rel STREQUAL "core/video_module")
    target_compile_definitions(${target} PRIVATE
      KEYANIM_VIDEO_MODULE_BUILD_PATH="$<TARGET_FILE:keyanim_video>")
  endif()
  target_link_libraries(${target} PRIVATE GTest::gtest_main GTest::gmock keyanim_warnings)
  target_compile_definitions(${target} PRIVATE
    KEYANIM_TEST_DATA_DIR="${KEYANIM_DATA_DIR}"
    KEYANIM_TEST_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
    KEYANIM_TEST_TMP_DIR="${KEYANIM_TEST_TMP_DIR}/${name}")
  if(NOT rel MATCHES "^(core|exporter)(/|$)")
    # Tests above the exporter may run the real program and load the plugin.
    target_compile_definitions(${target} PRIVATE
      KEYANIM_BINARY="$<TARGET_FILE:keyanim>"
      KEYANIM_PLUGIN_PATH="$<TARGET_FILE:keyanim_plugin>")
    add_dependencies(${target} keyanim keyanim_plugin)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "KEYANIM_DATA_DIR=${KEYANIM_DATA_DIR}" TIMEOUT 600)
endforeach()

# ctest-level tests of the command line, one .cmake file per command group.
set(KEYANIM_EXE $<TARGET_FILE:keyanim>)
file(GLOB _cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cmake)
foreach(f ${_cli_tests})
  include(${f})
endforeach()

if(KEYANIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# A shared library that is not a keyanim plugin (no entry points), for the
# loader's "missing entry point" error (tests/plugin/api/loader_test.cc).
if(TARGET plugin_api_tests)
  add_library(keyanim_no_entry_plugin MODULE ${CMAKE_CURRENT_SOURCE_DIR}/plugin/api/no_entry_plugin.cc)
  target_link_libraries(keyanim_no_entry_plugin PRIVATE keyanim_warnings)
  set_target_properties(keyanim_no_entry_plugin PROPERTIES
    PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins)
  target_compile_definitions(plugin_api_tests PRIVATE
    KEYANIM_NO_ENTRY_PLUGIN_PATH="$<TARGET_FILE:keyanim_no_entry_plugin>")
  add_dependencies(plugin_api_tests keyanim_no_entry_plugin)
  # Every entry point, but another API version (loader_test.cc).
  add_library(keyanim_wrong_version_plugin MODULE
              ${CMAKE_CURRENT_SOURCE_DIR}/plugin/api/wrong_version_plugin.cc)
  target_link_libraries(keyanim_wrong_version_plugin PRIVATE keyanim_plugin_api keyanim_warnings)
  set_target_properties(keyanim_wrong_version_plugin PROPERTIES
    PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins
    CXX_VISIBILITY_PRESET hidden)
  target_compile_definitions(plugin_api_tests PRIVATE
    KEYANIM_WRONG_VERSION_PLUGIN_PATH="$<TARGET_FILE:keyanim_wrong_version_plugin>")
  add_dependencies(plugin_api_tests keyanim_wrong_version_plugin)
endif()
