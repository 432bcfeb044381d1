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
