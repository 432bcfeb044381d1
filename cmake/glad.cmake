# glad is generated at configure time by Debian's python3-glad (never vendored).
# --reproducible uses the Khronos XML bundled with the package: no network.
find_program(KEYANIM_GLAD_EXECUTABLE glad REQUIRED)
set(KEYANIM_GLAD_DIR ${CMAKE_BINARY_DIR}/generated/glad)
set(KEYANIM_GLAD_API "gl:core=3.3,egl=1.5")
if(NOT EXISTS ${KEYANIM_GLAD_DIR}/src/gl.c OR NOT EXISTS ${KEYANIM_GLAD_DIR}/src/egl.c OR NOT EXISTS ${KEYANIM_GLAD_DIR}/.loader)
  message(STATUS "Generating glad (${KEYANIM_GLAD_API}) into ${KEYANIM_GLAD_DIR}")
  execute_process(
    COMMAND ${KEYANIM_GLAD_EXECUTABLE} --quiet --reproducible --api ${KEYANIM_GLAD_API}
            --out-path ${KEYANIM_GLAD_DIR} c --loader
    RESULT_VARIABLE _glad_rc OUTPUT_VARIABLE _glad_out ERROR_VARIABLE _glad_err)
  if(NOT _glad_rc EQUAL 0)
    message(FATAL_ERROR "glad generation failed (${_glad_rc}): ${_glad_err}")
  endif()
  file(WRITE ${KEYANIM_GLAD_DIR}/.loader "generated with --loader\n")
endif()
add_library(keyanim_glad STATIC ${KEYANIM_GLAD_DIR}/src/gl.c ${KEYANIM_GLAD_DIR}/src/egl.c)
target_include_directories(keyanim_glad SYSTEM PUBLIC ${KEYANIM_GLAD_DIR}/include)
target_link_libraries(keyanim_glad PUBLIC ${CMAKE_DL_LIBS})
