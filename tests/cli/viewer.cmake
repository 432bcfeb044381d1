# `keyanim view` and `keyanim render` on the command line.
set(_horse ${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed/horse_breed.glb)
add_test(NAME cli_view_missing_file COMMAND ${KEYANIM_EXE} view ${KEYANIM_TEST_TMP_DIR}/no_such.glb)
set_tests_properties(cli_view_missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_view_missing_file_message
         COMMAND ${KEYANIM_EXE} view ${KEYANIM_TEST_TMP_DIR}/no_such.glb)
set_tests_properties(cli_view_missing_file_message PROPERTIES
  PASS_REGULAR_EXPRESSION "^keyanim: error: [^\n]*no_such.glb: no such file\n$")
file(WRITE ${KEYANIM_TEST_TMP_DIR}/bad_rig.glb "this is not a model")
add_test(NAME cli_view_bad_file COMMAND ${KEYANIM_EXE} view ${KEYANIM_TEST_TMP_DIR}/bad_rig.glb)
set_tests_properties(cli_view_bad_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_view_bad_file_message COMMAND ${KEYANIM_EXE} view ${KEYANIM_TEST_TMP_DIR}/bad_rig.glb)
set_tests_properties(cli_view_bad_file_message PROPERTIES
  PASS_REGULAR_EXPRESSION "^keyanim: error: [^\n]*bad_rig.glb: [^\n]+\n$")
# Headless screenshot (EGL, no display needed), checked against the picture
# it must show: keyanim_gl's silhouette of the same frame of the same clip
# (the rig's first) from the same side camera (scripts/screenshot_check.cc says
# how the animal's pixels are told from the background and why they agree).
add_executable(keyanim_screenshot_check ${CMAKE_CURRENT_LIST_DIR}/scripts/screenshot_check.cc)
target_link_libraries(keyanim_screenshot_check PRIVATE keyanim_core keyanim_warnings)
set(_shot_dir ${KEYANIM_TEST_TMP_DIR})  # exists at configure time: the viewer makes no folders
add_test(NAME cli_view_screenshot_headless
         COMMAND ${KEYANIM_EXE} view ${_horse} --screenshot ${_shot_dir}/view_shot.png
                 --frame 3 --size 320x180)
set_tests_properties(cli_view_screenshot_headless PROPERTIES FIXTURES_SETUP view_shot)
add_test(NAME cli_view_screenshot_silhouettes
         COMMAND ${KEYANIM_EXE} render ${_horse} --size 320x180 --out ${_shot_dir}/view_shot_masks)
set_tests_properties(cli_view_screenshot_silhouettes PROPERTIES FIXTURES_SETUP view_shot
  PASS_REGULAR_EXPRESSION "rendered [0-9]+ skinned silhouettes 320x180")
add_test(NAME cli_view_screenshot_picture
         COMMAND keyanim_screenshot_check ${_shot_dir}/view_shot.png ${_shot_dir}/view_shot_masks/0003.png)
set_tests_properties(cli_view_screenshot_picture PROPERTIES FIXTURES_REQUIRED view_shot
  PASS_REGULAR_EXPRESSION "^picture matches the silhouette: [1-9][0-9]+ animal pixels")
# The check can fail: another frame's silhouette (a gallop moves its legs),
# and a picture without the animal's colour (the grey mask itself).
add_test(NAME cli_view_screenshot_picture_other_frame
         COMMAND keyanim_screenshot_check ${_shot_dir}/view_shot.png ${_shot_dir}/view_shot_masks/0009.png)
set_tests_properties(cli_view_screenshot_picture_other_frame PROPERTIES
  FIXTURES_REQUIRED view_shot PASS_REGULAR_EXPRESSION "^picture differs: ")
add_test(NAME cli_view_screenshot_picture_blank
         COMMAND keyanim_screenshot_check ${_shot_dir}/view_shot_masks/0003.png ${_shot_dir}/view_shot_masks/0003.png)
set_tests_properties(cli_view_screenshot_picture_blank PROPERTIES
  FIXTURES_REQUIRED view_shot PASS_REGULAR_EXPRESSION "^picture differs: 0 animal pixels")
# keyanim-view run directly takes the same arguments, without the word `view`.
if(TARGET keyanim-view)
add_test(NAME cli_view_host_direct
         COMMAND $<TARGET_FILE:keyanim-view> ${_horse} --screenshot ${_shot_dir}/direct_shot.png
                 --frame 3 --size 320x180)
set_tests_properties(cli_view_host_direct PROPERTIES FIXTURES_SETUP view_direct)
add_test(NAME cli_view_host_direct_picture
         COMMAND keyanim_screenshot_check ${_shot_dir}/direct_shot.png
                 ${_shot_dir}/view_shot_masks/0003.png)
set_tests_properties(cli_view_host_direct_picture PROPERTIES
  FIXTURES_REQUIRED "view_shot;view_direct"
  PASS_REGULAR_EXPRESSION "^picture matches the silhouette: [1-9][0-9]+ animal pixels")
endif()
# keyanim-view is a host of the plugin: its console knows the plugin's
# commands and the `view` it registers itself (which refuses a second window).
add_test(NAME cli_view_console_commands
         COMMAND ${KEYANIM_EXE} view ${_horse} --exec help --screenshot ${_shot_dir}/help_shot.png
                 --size 64x64)
set_tests_properties(cli_view_console_commands PROPERTIES
  PASS_REGULAR_EXPRESSION "\n  kaLoadRig [^\n]+\n.*\n  render [^\n]+\n.*\n  view [^\n]+window")
add_test(NAME cli_view_inside_view
         COMMAND ${KEYANIM_EXE} view ${_horse} --exec view --screenshot ${_shot_dir}/inner.png)
set_tests_properties(cli_view_inside_view PROPERTIES
  PASS_REGULAR_EXPRESSION "^keyanim: error: view: the viewer is already running\n$")
# Without keyanim-view beside it, `keyanim view` says where it looked, in one line.
add_test(NAME cli_view_without_viewer
         COMMAND ${CMAKE_COMMAND} -DKEYANIM=${KEYANIM_EXE} -DDIR=${KEYANIM_TEST_TMP_DIR}/no_viewer
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/view_missing_check.cmake)
set_tests_properties(cli_view_without_viewer PROPERTIES
  PASS_REGULAR_EXPRESSION "keyanim: error: view: [^\n]*no_viewer/keyanim-view: not found"
  FAIL_REGULAR_EXPRESSION "CMake Error")
# A real window under Xvfb, closed after 20 frames, exits 0.
add_test(NAME cli_view_window_xvfb
         COMMAND xvfb-run -a ${KEYANIM_EXE} view ${_horse} --exit-after 20 --size 640x360)
add_test(NAME cli_render_unknown_animation
         COMMAND ${KEYANIM_EXE} render ${_horse} --animation nope --out ${KEYANIM_TEST_TMP_DIR}/r)
set_tests_properties(cli_render_unknown_animation PROPERTIES
  PASS_REGULAR_EXPRESSION "error: [^\n]*horse_breed.glb: no animation 'nope' \\(it has: gallop")
add_test(NAME cli_render_side_pngs
         COMMAND ${KEYANIM_EXE} render ${_horse} --animation trot --size 96x48
                 --out ${KEYANIM_TEST_TMP_DIR}/render_trot)
set_tests_properties(cli_render_side_pngs PROPERTIES
  PASS_REGULAR_EXPRESSION "rendered 24 skinned silhouettes 96x48")
# The 10-parameter animation of `keyanim run` on the bundled sample, shot
# headless; then the PNG must exist and be non-empty.
set(_sample ${PROJECT_SOURCE_DIR}/assets/clips/horse_breed_gallop_plate)
set(_run10 ${KEYANIM_TEST_TMP_DIR}/view_params_run)
add_test(NAME cli_view_params_run
         COMMAND ${KEYANIM_EXE} --quiet run ${_sample}/clip.mp4 --rig ${_horse}
                 --poses ${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed/gallop.gt.csv
                 --frame-map ${_sample}/clip.json --out ${_run10})
set_tests_properties(cli_view_params_run PROPERTIES FIXTURES_SETUP view_params)
add_test(NAME cli_view_params_screenshot
         COMMAND ${KEYANIM_EXE} view ${_run10}/animation.params.json
                 --screenshot ${_run10}/params_shot.png --frame 5 --size 480x270)
set_tests_properties(cli_view_params_screenshot PROPERTIES FIXTURES_REQUIRED view_params
                     FIXTURES_SETUP view_params_shot)
add_test(NAME cli_view_params_screenshot_nonempty
         COMMAND ${CMAKE_COMMAND} -DFILE=${_run10}/params_shot.png
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/view_check.cmake)
set_tests_properties(cli_view_params_screenshot_nonempty PROPERTIES
                     FIXTURES_REQUIRED view_params_shot)
add_test(NAME cli_view_params_missing_rig
         COMMAND ${KEYANIM_EXE} view ${_run10}/animation.params.json
                 --rig ${KEYANIM_TEST_TMP_DIR}/no_rig.glb --screenshot ${_run10}/x.png)
set_tests_properties(cli_view_params_missing_rig PROPERTIES FIXTURES_REQUIRED view_params
  PASS_REGULAR_EXPRESSION "^keyanim: error: [^\n]*no_rig.glb: no such file\n$")
# The params file in a real window (panel with the ten sliders and the key
# markers) under Xvfb, closed after 20 frames, exits 0.
add_test(NAME cli_view_params_window_xvfb
         COMMAND xvfb-run -a ${KEYANIM_EXE} view ${_run10}/animation.params.json --exit-after 20
                 --size 900x600)
set_tests_properties(cli_view_params_window_xvfb PROPERTIES FIXTURES_REQUIRED view_params)
# The mask overlay (--mask-overlay, the console's `masks`) on the sample
# clip's `keyanim silhouettes` folder: the screenshot shows the mask's tint
# where frame 3's mask is (scripts/overlay_check.cc), and the shot without
# it does not. A folder without masks/ (a run folder: core's writer makes
# none) and a scene without a video are one-line errors.
set(_ov_sil ${KEYANIM_TEST_TMP_DIR}/overlay_sil)
add_executable(keyanim_overlay_check ${CMAKE_CURRENT_LIST_DIR}/scripts/overlay_check.cc)
target_link_libraries(keyanim_overlay_check PRIVATE keyanim_core keyanim_warnings)
add_test(NAME cli_view_overlay_silhouettes
         COMMAND ${KEYANIM_EXE} silhouettes ${_sample}/clip.mp4 --out ${_ov_sil})
set_tests_properties(cli_view_overlay_silhouettes PROPERTIES FIXTURES_SETUP view_overlay
  PASS_REGULAR_EXPRESSION "silhouettes: 12 frames")
add_test(NAME cli_view_overlay_screenshot
         COMMAND ${KEYANIM_EXE} view ${_horse} --silhouettes ${_ov_sil} --mask-overlay
                 --screenshot ${_shot_dir}/overlay_on.png --frame 3 --size 640x360)
set_tests_properties(cli_view_overlay_screenshot PROPERTIES FIXTURES_REQUIRED view_overlay
                     FIXTURES_SETUP view_overlay_shots)
add_test(NAME cli_view_overlay_plain
         COMMAND ${KEYANIM_EXE} view ${_horse} --silhouettes ${_ov_sil}
                 --screenshot ${_shot_dir}/overlay_off.png --frame 3 --size 640x360)
set_tests_properties(cli_view_overlay_plain PROPERTIES FIXTURES_REQUIRED view_overlay
                     FIXTURES_SETUP view_overlay_shots)
add_test(NAME cli_view_overlay_picture
         COMMAND keyanim_overlay_check ${_shot_dir}/overlay_on.png ${_shot_dir}/overlay_off.png
                 ${_ov_sil}/masks/0003.png)
set_tests_properties(cli_view_overlay_picture PROPERTIES FIXTURES_REQUIRED view_overlay_shots
  PASS_REGULAR_EXPRESSION "^overlay on the mask: [0-9]+ tint pixels")
# The check can fail: the plain shot has no tint.
add_test(NAME cli_view_overlay_picture_plain
         COMMAND keyanim_overlay_check ${_shot_dir}/overlay_off.png ${_shot_dir}/overlay_off.png
                 ${_ov_sil}/masks/0003.png)
set_tests_properties(cli_view_overlay_picture_plain PROPERTIES FIXTURES_REQUIRED view_overlay_shots
  PASS_REGULAR_EXPRESSION "^no overlay: 0 tint pixels")
add_test(NAME cli_view_overlay_console_word
         COMMAND ${KEYANIM_EXE} view ${_horse} --silhouettes ${_ov_sil} --exec "masks on"
                 --screenshot ${_shot_dir}/overlay_word.png --frame 3 --size 640x360)
set_tests_properties(cli_view_overlay_console_word PROPERTIES FIXTURES_REQUIRED view_overlay
  PASS_REGULAR_EXPRESSION "^mask overlay on: [^\n]*overlay_sil/masks \\(12 frames\\)\n$")
# A run folder holds the masks too: the overlay on its animation, checked
# against its own frame-3 mask.
add_test(NAME cli_view_overlay_run_folder
         COMMAND sh -c "${KEYANIM_EXE} view ${_run10}/animation.params.json --mask-overlay --screenshot ${_run10}/overlay_on.png --frame 3 --size 640x360 && ${KEYANIM_EXE} view ${_run10}/animation.params.json --screenshot ${_run10}/overlay_off.png --frame 3 --size 640x360 && $<TARGET_FILE:keyanim_overlay_check> ${_run10}/overlay_on.png ${_run10}/overlay_off.png ${_run10}/masks/0003.png")
set_tests_properties(cli_view_overlay_run_folder PROPERTIES FIXTURES_REQUIRED view_params
  PASS_REGULAR_EXPRESSION "overlay on the mask: [0-9]+ tint pixels, 100.0 % inside the mask's box")
# The same folder without its masks: the one-line error naming the folder.
add_test(NAME cli_view_overlay_no_masks
         COMMAND sh -c "rm -rf ${_run10}_nomasks && cp -r ${_run10} ${_run10}_nomasks && rm -rf ${_run10}_nomasks/masks && ${KEYANIM_EXE} view ${_run10}_nomasks/animation.params.json --mask-overlay --screenshot ${_run10}_nomasks/overlay.png")
set_tests_properties(cli_view_overlay_no_masks PROPERTIES FIXTURES_REQUIRED view_params
  PASS_REGULAR_EXPRESSION
  "^keyanim: error: [^\n]*view_params_run_nomasks/masks: no masks folder \\(`keyanim silhouettes VIDEO --out DIR` writes it\\)\n$")
add_test(NAME cli_view_overlay_no_video
         COMMAND ${KEYANIM_EXE} view ${_horse} --mask-overlay --screenshot ${_shot_dir}/nov.png)
set_tests_properties(cli_view_overlay_no_video PROPERTIES
  PASS_REGULAR_EXPRESSION "^keyanim: error: view: no video in the inset to overlay the masks on\n$")
add_test(NAME cli_view_overlay_bad_word
         COMMAND ${KEYANIM_EXE} view ${_horse} --silhouettes ${_ov_sil} --exec "masks maybe"
                 --screenshot ${_shot_dir}/overlay_bad.png)
set_tests_properties(cli_view_overlay_bad_word PROPERTIES FIXTURES_REQUIRED view_overlay
  PASS_REGULAR_EXPRESSION "^keyanim: error: view: masks: 'maybe': expected on, off or nothing \\(toggle\\)\n$")
# The overlay in a real window (the panel's inset and strip) under Xvfb, closed after 20 frames.
add_test(NAME cli_view_overlay_window_xvfb
         COMMAND xvfb-run -a ${KEYANIM_EXE} view ${_horse} --silhouettes ${_ov_sil} --mask-overlay
                 --exit-after 20 --size 900x600)
set_tests_properties(cli_view_overlay_window_xvfb PROPERTIES FIXTURES_REQUIRED view_overlay)
