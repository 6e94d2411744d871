find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test_*.cpp, each with many TESTs (a CGAL+Eigen translation unit
# costs tens of seconds, so keep them few).
file(GLOB FEATURE_LINES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${FEATURE_LINES_TESTS})
  get_filename_component(t ${src} NAME_WE)
  add_executable(${t} ${src})
  target_link_libraries(${t} PRIVATE CGAL::Feature_lines GTest::gtest_main)
  target_compile_definitions(${t} PRIVATE FEATURE_LINES_DATA_DIR="${FEATURE_LINES_DATA_DIR}")
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endforeach()
# The tests of the pipeline link its instances (see the top-level CMakeLists.txt).
feature_lines_use_instances(test_detect)
feature_lines_use_instances(test_robustness)
# The pipeline tests also run the command-line tool.
add_dependencies(test_detect feature_lines)
target_compile_definitions(test_detect PRIVATE FEATURE_LINES_TOOL="$<TARGET_FILE:feature_lines>")
add_dependencies(test_robustness feature_lines)
target_compile_definitions(test_robustness PRIVATE FEATURE_LINES_TOOL="$<TARGET_FILE:feature_lines>")
