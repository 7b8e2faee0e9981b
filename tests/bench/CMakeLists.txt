# Google Benchmark executables (not run by CTest: speed is measured here, never in unit tests).
# Run e.g. build/tests/bench/bench_projection --benchmark_min_time=1
find_package(benchmark REQUIRED)
function(lps_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE lps_test_support benchmark::benchmark ${ARG_LIBS})
endfunction()

lps_add_benchmark(bench_projection SOURCES bench_projection.cpp LIBS lps_model)
lps_add_benchmark(bench_annotation SOURCES bench_annotation.cpp LIBS lps_model)
if(TARGET lps_widgets)
  lps_add_benchmark(bench_studio SOURCES bench_studio.cpp LIBS lps_widgets)
endif()
lps_add_benchmark(bench_eval SOURCES bench_eval.cpp LIBS lps_model)
lps_add_benchmark(bench_simulate SOURCES bench_simulate.cpp LIBS lps_model)
lps_add_benchmark(bench_nuscenes SOURCES bench_nuscenes.cpp LIBS lps_model)
