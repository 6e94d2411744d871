# Each example is a small program quoted by the manual; ctest runs each one.
set(FEATURE_LINES_EXAMPLES feature_lines)
foreach(e ${FEATURE_LINES_EXAMPLES})
  add_executable(${e} ${e}.cpp)
  target_link_libraries(${e} PRIVATE CGAL::Feature_lines)
endforeach()
install(TARGETS feature_lines RUNTIME DESTINATION bin)

if(BUILD_TESTING AND FEATURE_LINES_DATA_DIR)
  add_test(NAME example_feature_lines_fandisk
           COMMAND feature_lines ${FEATURE_LINES_DATA_DIR}/meshes/fandisk.off)
endif()
