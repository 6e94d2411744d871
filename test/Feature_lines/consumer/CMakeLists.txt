# A project outside the package's tree that uses the installed package (test package_consumer).
cmake_minimum_required(VERSION 3.16...3.25)
project(Feature_lines_consumer LANGUAGES CXX)

find_package(CGAL_Feature_lines 1 REQUIRED) # version 1.x, through CGAL_Feature_linesConfigVersion.cmake
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Feature_lines)
