find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test_*.cpp, each with many TESTs (a CGAL+Eigen translation unit
# costs tens of seconds, so keep them few). The meshes and metrics they share are in test/support.
file(GLOB FEATURE_LINES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${FEATURE_LINES_TESTS})
  get_filename_component(t ${src} NAME_WE)
  add_executable(${t} ${src})
  target_link_libraries(${t} PRIVATE feature_lines_test_support GTest::gtest_main)
  target_compile_definitions(${t} PRIVATE FEATURE_LINES_DATA_DIR="${FEATURE_LINES_DATA_DIR}")
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endforeach()
# The tests of the pipeline and of its shared stages link their instances (see the top-level CMakeLists.txt).
foreach(t test_detect test_robustness test_generic_meshes test_valley_lines test_input_analysis)
  feature_lines_use_instances(${t})
endforeach()
# The pipeline tests also run the command-line tool.
add_dependencies(test_detect feature_lines)
target_compile_definitions(test_detect PRIVATE FEATURE_LINES_TOOL="$<TARGET_FILE:feature_lines>")
add_dependencies(test_robustness feature_lines)
target_compile_definitions(test_robustness PRIVATE FEATURE_LINES_TOOL="$<TARGET_FILE:feature_lines>")
# Batch mode runs the tool; the test reads records with the tool's run_record.h.
add_dependencies(test_batch feature_lines)
target_compile_definitions(test_batch PRIVATE FEATURE_LINES_TOOL="$<TARGET_FILE:feature_lines>")
target_include_directories(test_batch PRIVATE ${PROJECT_SOURCE_DIR}/examples/Feature_lines)
# The GNU parallel recipe of the manual on CGAL's data set; skipped when parallel is not installed.
if(FEATURE_LINES_DATA_DIR)
  add_test(NAME batch_gnu_parallel_recipe
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel_recipe.sh $<TARGET_FILE:feature_lines>
                   ${CMAKE_CURRENT_BINARY_DIR}/parallel_recipe ${FEATURE_LINES_DATA_DIR})
  set_tests_properties(batch_gnu_parallel_recipe PROPERTIES SKIP_RETURN_CODE 77 LABELS unit)
endif()
# The installed package: a project outside the tree finds it with find_package(CGAL_Feature_lines) and
# builds and runs against it (one small translation unit).
add_test(NAME package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/installed_package
                 -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DCONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CCACHE_PROGRAM} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_installed_package.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 900 LABELS package)
# OpenMesh (Debian: libopenmesh-dev), where found: its TriMesh_ArrayKernelT joins the generic mesh types.
find_package(OpenMesh CONFIG QUIET)
if(TARGET OpenMeshCore)
  target_link_libraries(test_generic_meshes PRIVATE OpenMeshCore)
  target_compile_definitions(test_generic_meshes PRIVATE FEATURE_LINES_WITH_OPENMESH)
endif()
# The generic mesh types are two translation units (compile memory).
target_sources(test_generic_meshes PRIVATE generic_meshes_polyhedron_and_lcc.cpp)
# VTK's own readers open the tool's .obj, .ply and .vtk outputs (Debian's python3-vtk9 is built for
# /usr/bin/python3); skipped (77) where VTK's Python modules are absent.
find_program(FEATURE_LINES_SYSTEM_PYTHON python3 HINTS /usr/bin)
if(FEATURE_LINES_SYSTEM_PYTHON)
  add_test(NAME tool_outputs_open_in_vtk
           COMMAND ${FEATURE_LINES_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/vtk_readers.py $<TARGET_FILE:feature_lines>)
  set_tests_properties(tool_outputs_open_in_vtk PROPERTIES SKIP_RETURN_CODE 77 LABELS unit)
  # The truth of the CAD-exact benchmark (gmsh's Python module, python3-gmsh); skipped (77) without it.
  add_test(NAME cad_benchmark_truth COMMAND ${FEATURE_LINES_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cad_cases_check.py)
  set_tests_properties(cad_benchmark_truth PROPERTIES SKIP_RETURN_CODE 77 LABELS unit)
endif()
