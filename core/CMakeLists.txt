# keyanim_core: plain C++17 over Eigen. OpenCV is only included by the
# adapters core/src/video/**/opencv_*.{cc,h}; no header under include/ names
# an OpenCV type.
#
# Four targets (include/keyanim/video/video_module.h has the contract):
#   keyanim_core_common  OBJECT  everything but the video pipeline (rig, anim,
#                                model, keys, cycles, weights, render, the pure
#                                parts of video: options, measures, file I/O of
#                                silhouettes).
#   keyanim_video_impl   STATIC  common + core/src/video's pipeline and OpenCV:
#                                the white-box video tests link it directly.
#   keyanim_video        MODULE  libkeyanim_video.so: the pipeline behind one
#                                table (src/video_module/module_entry.cc).
#   keyanim_core         STATIC  common + forwarders that load the module on
#                                first use: what every layer above links, so
#                                a command that reads no video never loads
#                                OpenCV's ~250 shared libraries.
file(GLOB_RECURSE _core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
file(GLOB_RECURSE _video_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/video/*.cc)
file(GLOB _video_module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/video_module/*.cc)
# The parts of video/ that need no image library stay in the common objects.
foreach(_pure silhouette_options mask/mask_measures prompt silhouettes_io mask_file_name)
  list(REMOVE_ITEM _video_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/video/${_pure}.cc)
endforeach()
set(_common_sources ${_core_sources})
list(REMOVE_ITEM _common_sources ${_video_sources} ${_video_module_sources})

function(keyanim_core_settings target)
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  # Private headers shared across modules (base/lanes.h): "base/...", "video/...".
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC Eigen3::Eigen
                        PRIVATE nlohmann_json::nlohmann_json keyanim_warnings)
endfunction()

add_library(keyanim_core_common OBJECT ${_common_sources})
keyanim_core_settings(keyanim_core_common)

add_library(keyanim_video_impl STATIC ${_video_sources} $<TARGET_OBJECTS:keyanim_core_common>)
keyanim_core_settings(keyanim_video_impl)
target_link_libraries(keyanim_video_impl PRIVATE ${OpenCV_LIBS} PNG::PNG)
target_include_directories(keyanim_video_impl PRIVATE ${OpenCV_INCLUDE_DIRS})

add_library(keyanim_video MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/video_module/module_entry.cc)
keyanim_core_settings(keyanim_video)
target_link_libraries(keyanim_video PRIVATE keyanim_video_impl)
# Only the entry point leaves the module, and its own calls bind inside it:
# a host's forwarders of the same names (keyanim_core) never interpose.
target_link_options(keyanim_video PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic)
if(NOT KEYANIM_BUILD_FUZZERS)
  # Every symbol resolved at link time; a sanitizer build leaves the
  # sanitizer's runtime to the executable that loads the module.
  target_link_options(keyanim_video PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(keyanim_video PROPERTIES
  PREFIX "lib" OUTPUT_NAME keyanim_video
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

list(REMOVE_ITEM _video_module_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/video_module/module_entry.cc)
add_library(keyanim_core STATIC ${_video_module_sources} $<TARGET_OBJECTS:keyanim_core_common>)
add_library(keyanim::core ALIAS keyanim_core)
keyanim_core_settings(keyanim_core)
target_link_libraries(keyanim_core PUBLIC ${CMAKE_DL_LIBS})
# The module's place in this build tree, the last place the loader looks.
target_compile_definitions(keyanim_core PRIVATE
  KEYANIM_VIDEO_MODULE_BUILD_PATH="$<TARGET_FILE:keyanim_video>")
# Whatever links keyanim_core may call into the module at run time.
add_dependencies(keyanim_core keyanim_video)
