find_package(GTest REQUIRED)
include(GoogleTest)

# Few executables, many TESTs: each CGAL+Eigen translation unit costs tens of seconds.
foreach(t test_foundation)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE CGAL::Feature_lines GTest::gtest_main)
  target_compile_definitions(${t} PRIVATE FEATURE_LINES_DATA_DIR="${FEATURE_LINES_DATA_DIR}")
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60)
endforeach()
