# Benchmarks (Release): cmake -DFEATURE_LINES_BUILD_BENCHMARKS=ON; see benchmark/README.md.
foreach(b quality_benchmark performance_benchmark baseline_table)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE CGAL::Feature_lines)
endforeach()
# The quality benchmarks score against the ground truth of the tests (test/support).
target_link_libraries(quality_benchmark PRIVATE feature_lines_test_support)
target_link_libraries(baseline_table PRIVATE feature_lines_test_support)
