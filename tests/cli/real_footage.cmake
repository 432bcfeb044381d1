# `keyanim run` without poses on the shared real clips (DAVIS 2016): the whole
# chain gives keys, the pose template and the report, with the segmentation
# auto picks and with a prompt (GrabCut from the dog's box on frame 0, the box
# of its hand-made mask). Skipped where the shared data is absent.
set(_real ${KEYANIM_DATA_DIR}/real)
set(_real_out ${KEYANIM_TEST_TMP_DIR}/cli_real)
set(_real_rig_davis_dog wolf)
set(_real_rig_davis_goat deer)
set(_real_rig_davis_horsejump-high horse)
foreach(clip davis_dog davis_goat davis_horsejump-high)
  set(_rig ${KEYANIM_DATA_DIR}/rigs/${_real_rig_${clip}}/${_real_rig_${clip}}.glb)
  add_test(NAME cli.run.real.${clip}
    COMMAND sh -c "test -f ${_real}/${clip}/clip.mp4 || { echo 'no shared data at ${_real}/${clip}: skipped'; exit 77; }; rm -rf ${_real_out}/${clip} && ${KEYANIM_EXE} run ${_real}/${clip}/clip.mp4 --rig ${_rig} --out ${_real_out}/${clip} && test -f ${_real_out}/${clip}/masks/0000.png && echo MASKS_WRITTEN")
  set_tests_properties(cli.run.real.${clip} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
    PASS_REGULAR_EXPRESSION "[0-9]+ frames; keys \\(condition, affine\\): {[0-9]+, [0-9]+, [0-9]+, [0-9]+}.*wrote [^\n]*pose_template.glb.*wrote [^\n]*report.html.*MASKS_WRITTEN")
endforeach()
add_test(NAME cli.run.real.davis_dog_prompt
  COMMAND sh -c "test -f ${_real}/davis_dog/clip.mp4 || { echo 'no shared data: skipped'; exit 77; }; rm -rf ${_real_out}/dog_prompt && ${KEYANIM_EXE} run ${_real}/davis_dog/clip.mp4 --rig ${KEYANIM_DATA_DIR}/rigs/wolf/wolf.glb --out ${_real_out}/dog_prompt --method grabcut --box 151,11,361,294")
set_tests_properties(cli.run.real.davis_dog_prompt PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
  PASS_REGULAR_EXPRESSION "silhouettes: 60 frames, method grabcut.*60 frames; keys \\(condition, affine\\).*wrote [^\n]*report.html")
# A malformed prompt is refused before any work, naming the flag.
add_test(NAME cli.run.bad_box
  COMMAND ${CMAKE_COMMAND} -DEXE=${KEYANIM_EXE}
          "-DARGS=run;${PROJECT_SOURCE_DIR}/assets/clips/horse_breed_gallop_plate/clip.mp4;--rig;${PROJECT_SOURCE_DIR}/assets/rigs/horse_breed/horse_breed.glb;--out;${_real_out}/never;--method;grabcut;--box;1,2,3"
          "-DEXPECT=run: --box '1,2,3': expected X,Y,W,H"
          -DNEVER=${_real_out}/never
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/scripts/expect_error.cmake)
# Method auto on real footage: the pan's masks spread over the whole frame
# (mask_spread.h). Without the learned model it says so and what to do, and
# warns on the frames; with it, it switches to the model (skipped where the
# model is not installed).
add_test(NAME cli.silhouettes.real.spread_without_model
  COMMAND sh -c "test -f ${_real}/davis_goat/clip.mp4 || { echo 'no shared data: skipped'; exit 77; }; rm -rf ${_real_out}/spread && ${KEYANIM_EXE} silhouettes ${_real}/davis_goat/clip.mp4 --out ${_real_out}/spread --model ${_real_out}/no_model.onnx")
set_tests_properties(cli.silhouettes.real.spread_without_model PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
  PASS_REGULAR_EXPRESSION "auto picked pan: the camera moves [^\n]*; its masks spread over the frame \\(median confidence 0\\.[0-9]+\\): give a --box, or install the learned model \\([^\n]*no_model\\.onnx: absent; scripts/setup_learned\\.sh\\)\nsilhouettes: warning: low confidence on [0-9]+ frames")
add_test(NAME cli.silhouettes.real.spread_to_learned
  COMMAND sh -c "m=\${XDG_CACHE_HOME:-\$HOME/.cache}/keyanim/isnet_medium_fp32.onnx; test -f \$m || { echo \"\$m absent: run scripts/setup_learned.sh; skipped\"; exit 77; }; test -f ${_real}/davis_horsejump-high/clip.mp4 || { echo 'no shared data: skipped'; exit 77; }; rm -rf ${_real_out}/spread_learned && ${KEYANIM_EXE} silhouettes ${_real}/davis_horsejump-high/clip.mp4 --out ${_real_out}/spread_learned --truth ${_real}/davis_horsejump-high/masks")
# Measured 0.68 mean IoU (pan: 0.20): the regex asks for at least 0.5.
set_tests_properties(cli.silhouettes.real.spread_to_learned PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
  PASS_REGULAR_EXPRESSION "auto picked learned: [^\n]*its masks spread over the frame [^\n]*: the learned model instead.*mean IoU 0\\.[5-9][0-9]* over 50 frames")
