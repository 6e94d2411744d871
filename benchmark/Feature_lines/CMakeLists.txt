# Benchmarks (Release): cmake -DFEATURE_LINES_BUILD_BENCHMARKS=ON; see benchmark/README.md.
foreach(b quality_benchmark performance_benchmark baseline_table)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE CGAL::Feature_lines)
endforeach()
