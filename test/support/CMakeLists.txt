# Helpers shared by the tests and the benchmarks, header-only: generated meshes (test_meshes.h),
# CAD-like meshes with their exact creases (cad_meshes.h), and line-quality scoring against ground
# truth (quality_metrics.h). A target links feature_lines_test_support and includes them by name.
add_library(feature_lines_test_support INTERFACE)
target_include_directories(feature_lines_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(feature_lines_test_support INTERFACE CGAL::Feature_lines)
