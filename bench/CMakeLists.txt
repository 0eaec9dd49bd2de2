find_package(benchmark REQUIRED)
# Every bench/bench_*.cpp is one Google Benchmark executable.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(b ${_benches})
  get_filename_component(n ${b} NAME_WE)
  add_executable(${n} ${b})
  target_link_libraries(${n} PRIVATE vleader::common vleader::scene vleader::planner vleader::scenarios
    vleader::render vleader::importers benchmark::benchmark)
  target_compile_definitions(${n} PRIVATE VLEADER_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios"
    VLEADER_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  vleader_warnings(${n})
endforeach()

# The scaling figure of docs/performance.md from scripts/scaling-benchmark's CSV (not a benchmark).
add_executable(scaling_plot ${CMAKE_CURRENT_SOURCE_DIR}/scaling_plot.cpp)
target_link_libraries(scaling_plot PRIVATE vleader::render)
vleader_warnings(scaling_plot)
# bench_scaling's generated scenarios are the long-flight test's too.
target_include_directories(bench_scaling PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
