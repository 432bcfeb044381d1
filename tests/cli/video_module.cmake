# The video module (core/include/keyanim/video/video_module.h) is loaded on
# first use: commands that read no video run without it, the others name it
# in their one-line error when it cannot be loaded.
set(_vm_clip ${PROJECT_SOURCE_DIR}/assets/clips/horse_breed_gallop_plate/clip.mp4)
set(_vm_rig ${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed/horse_breed.glb)
set(_vm_tmp ${CMAKE_BINARY_DIR}/test_tmp/cli_video_module)
set(_vm_missing ${_vm_tmp}/no_such_dir/libkeyanim_video.so)

# No OpenCV among the plugin's own dependencies: it is the module's alone
# (Assimp is the plugin's: that the listing is read at all).
add_test(NAME cli.video_module.plugin_needs_no_opencv
  COMMAND sh -c "p=$(objdump -p '$<TARGET_FILE:keyanim_plugin>' | grep NEEDED); m=$(objdump -p '$<TARGET_FILE:keyanim_video>' | grep NEEDED); echo \"$p\" | grep -q opencv && echo PLUGIN_LINKS_OPENCV; echo \"$p\" | grep -q libassimp && echo PLUGIN_LINKS_ASSIMP; echo \"$m\" | grep -q libopencv_videoio && echo MODULE_LINKS_VIDEOIO; true")
set_tests_properties(cli.video_module.plugin_needs_no_opencv PROPERTIES
  PASS_REGULAR_EXPRESSION "PLUGIN_LINKS_ASSIMP\nMODULE_LINKS_VIDEOIO"
  FAIL_REGULAR_EXPRESSION "PLUGIN_LINKS_OPENCV")

# `rig info` never touches the module: it works with the module path broken.
add_test(NAME cli.video_module.rig_info_without_module
  COMMAND ${CMAKE_COMMAND} -E env KEYANIM_VIDEO_MODULE=${_vm_missing}
          ${KEYANIM_EXE} rig info ${_vm_rig})
set_tests_properties(cli.video_module.rig_info_without_module PROPERTIES
  PASS_REGULAR_EXPRESSION "horse_breed.glb \\(gltf\\): 49 joints")

# A video command without its module: one line naming the clip and the module.
add_test(NAME cli.video_module.missing
  COMMAND ${CMAKE_COMMAND} -E env KEYANIM_VIDEO_MODULE=${_vm_missing}
          ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE}
          "-DARGS=silhouettes;${_vm_clip};--out;${_vm_tmp}/never"
          "-DEXPECT=silhouettes: [^ ]*clip\\.mp4: the video module [^ ]*no_such_dir/libkeyanim_video\\.so is missing \\(the path KEYANIM_VIDEO_MODULE names\\)"
          -DNEVER=${_vm_tmp}/never
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/expect_error.cmake)
