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
# The pipeline tests also run the command-line tool.
add_dependencies(test_detect feature_lines)
target_compile_definitions(test_detect PRIVATE FEATURE_LINES_TOOL="$<TARGET_FILE:feature_lines>")
add_dependencies(test_robustness feature_lines)
target_compile_definitions(test_robustness PRIVATE FEATURE_LINES_TOOL="$<TARGET_FILE:feature_lines>")
# VTK's own readers open the tool's .obj, .ply and .vtk outputs (Debian's python3-vtk9 is built for
# /usr/bin/python3); skipped (77) where VTK's Python modules are absent.
find_program(FEATURE_LINES_SYSTEM_PYTHON python3 HINTS /usr/bin)
if(FEATURE_LINES_SYSTEM_PYTHON)
  add_test(NAME tool_outputs_open_in_vtk
           COMMAND ${FEATURE_LINES_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/vtk_readers.py $<TARGET_FILE:feature_lines>)
  set_tests_properties(tool_outputs_open_in_vtk PROPERTIES SKIP_RETURN_CODE 77 LABELS unit)
endif()
