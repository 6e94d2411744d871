cmake_minimum_required(VERSION 3.16...3.25)
project(CGAL_Feature_lines LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER) # a launcher given on the command line wins (benchmark/time_compile.sh)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# include(CTest) must precede find_package(CGAL): CGAL declares BUILD_TESTING OFF otherwise.
include(CTest)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "CGAL Feature Lines needs Eigen 3.3 or later (Debian: libeigen3-dev)")
endif()
option(FEATURE_LINES_WITH_TBB "Use TBB for parallel loops when it is found" ON)
if(FEATURE_LINES_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
endif()

add_library(CGAL_Feature_lines INTERFACE)
add_library(CGAL::Feature_lines ALIAS CGAL_Feature_lines)
target_include_directories(CGAL_Feature_lines INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_features(CGAL_Feature_lines INTERFACE cxx_std_17)
target_link_libraries(CGAL_Feature_lines INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(CGAL_Feature_lines INTERFACE CGAL::TBB_support)
endif()

# Every target (tests, tool, examples) with ASan and UBSan; a UBSan report aborts, so it fails the test.
option(FEATURE_LINES_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(FEATURE_LINES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# CGAL's data set (Debian: libcgal-demo, data.tar.gz) for tests and examples on real meshes.
set(FEATURE_LINES_DATA_DIR "" CACHE PATH "Folder holding CGAL's data set (with meshes/fandisk.off)")

# detect_feature_lines() compiled once for the tests and examples (each instantiation of the pipeline costs
# about 90 s of CPU at -O2, and most of it is the same for every named-parameter pack): a library of explicit
# instances and a header, force-included into the targets that call the pipeline, that declares them extern.
# See test/Feature_lines/instances/pipeline_instances.h and benchmark/README.md ("Build cost").
# scripts/test.sh and scripts/test_sanitizers.sh turn it on.
option(FEATURE_LINES_SHARED_INSTANCES "Compile detect_feature_lines() once for the tests and examples" OFF)
set(FEATURE_LINES_INSTANCES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/test/Feature_lines/instances)
if(FEATURE_LINES_SHARED_INSTANCES)
  add_library(feature_lines_instances STATIC ${FEATURE_LINES_INSTANCES_DIR}/instances_A.cpp
                                             ${FEATURE_LINES_INSTANCES_DIR}/instances_B.cpp)
  target_link_libraries(feature_lines_instances PUBLIC CGAL::Feature_lines)
endif()
function(feature_lines_use_instances target)
  if(FEATURE_LINES_SHARED_INSTANCES)
    target_link_libraries(${target} PRIVATE feature_lines_instances)
    target_compile_options(${target} PRIVATE "SHELL:-include ${FEATURE_LINES_INSTANCES_DIR}/pipeline_instances.h")
  endif()
endfunction()

add_subdirectory(examples/Feature_lines)
add_subdirectory(doc/Feature_lines)
option(FEATURE_LINES_BUILD_BENCHMARKS "Build the benchmarks" OFF)
if(BUILD_TESTING OR FEATURE_LINES_BUILD_BENCHMARKS)
  add_subdirectory(test/support) # feature_lines_test_support: the meshes and metrics of the tests and benchmarks
endif()
if(BUILD_TESTING)
  add_subdirectory(test/Feature_lines)
endif()
if(FEATURE_LINES_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Feature_lines)
endif()

# The installed package: headers, and CGAL_Feature_linesConfig.cmake defining CGAL::Feature_lines
# for find_package(CGAL_Feature_lines) (component "development"; the tool is in the default component).
include(CMakePackageConfigHelpers)
set(FEATURE_LINES_VERSION 1.0.0)
set(FEATURE_LINES_CMAKE_DIR lib/cmake/CGAL_Feature_lines)
if(TARGET CGAL::TBB_support) # the exported target links it, so the consumer must find TBB too
  set(FEATURE_LINES_INSTALLED_WITH_TBB TRUE)
else()
  set(FEATURE_LINES_INSTALLED_WITH_TBB FALSE)
endif()
install(DIRECTORY include/CGAL DESTINATION include COMPONENT development)
set_target_properties(CGAL_Feature_lines PROPERTIES EXPORT_NAME Feature_lines)
install(TARGETS CGAL_Feature_lines EXPORT CGAL_Feature_lines_targets COMPONENT development)
install(EXPORT CGAL_Feature_lines_targets NAMESPACE CGAL:: FILE CGAL_Feature_linesTargets.cmake
        DESTINATION ${FEATURE_LINES_CMAKE_DIR} COMPONENT development)
configure_package_config_file(cmake/CGAL_Feature_linesConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Feature_linesConfig.cmake INSTALL_DESTINATION ${FEATURE_LINES_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CGAL_Feature_linesConfigVersion.cmake
  VERSION ${FEATURE_LINES_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Feature_linesConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Feature_linesConfigVersion.cmake
        DESTINATION ${FEATURE_LINES_CMAKE_DIR} COMPONENT development)
