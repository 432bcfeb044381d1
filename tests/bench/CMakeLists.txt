# Benchmarks (Google Benchmark): speed targets are checked here, never in unit
# tests. Each *_bench.cc is one program; run them with scripts/bench.sh.
find_package(benchmark REQUIRED)
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(f ${_benches})
  get_filename_component(name ${f} NAME_WE)
  add_executable(${name} ${f})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
  target_link_libraries(${name} PRIVATE keyanim::plugin keyanim_exporter keyanim_core
                        benchmark::benchmark ${OpenCV_LIBS} keyanim_gl keyanim_warnings)
  target_compile_definitions(${name} PRIVATE KEYANIM_TEST_DATA_DIR="${KEYANIM_DATA_DIR}"
    KEYANIM_TEST_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets" KEYANIM_TEST_TMP_DIR="${CMAKE_BINARY_DIR}/test_tmp/bench"
    KEYANIM_BENCH_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()

# The key-weight estimators' ablation (docs/weights.md): a plain program printing a
# Markdown table, not a Google Benchmark.
add_executable(weights_ablation ${CMAKE_CURRENT_SOURCE_DIR}/weights_ablation.cc
                                ${CMAKE_CURRENT_SOURCE_DIR}/ablation_support.cc
                                ${CMAKE_CURRENT_SOURCE_DIR}/suggest_rows.cc)
target_link_libraries(weights_ablation PRIVATE keyanim_exporter keyanim_core fmt::fmt
                      ${OpenCV_LIBS} keyanim_warnings)
target_compile_definitions(weights_ablation PRIVATE KEYANIM_TEST_DATA_DIR="${KEYANIM_DATA_DIR}")
# The lowest span floor over key sets (docs/weights.md, "4 keys"): a bound on every criterion.
add_executable(floor_search ${CMAKE_CURRENT_SOURCE_DIR}/floor_search.cc
                            ${CMAKE_CURRENT_SOURCE_DIR}/ablation_support.cc)
target_link_libraries(floor_search PRIVATE keyanim_exporter keyanim_core fmt::fmt
                      ${OpenCV_LIBS} keyanim_warnings)
target_compile_definitions(floor_search PRIVATE KEYANIM_TEST_DATA_DIR="${KEYANIM_DATA_DIR}")
