# The package documentation: `cmake --build <build> --target doc` writes HTML to <build>/doc/html.
find_package(Doxygen OPTIONAL_COMPONENTS dot)

if(NOT DOXYGEN_FOUND)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E echo "Doxygen was not found: install it (Debian: apt-get install -y doxygen graphviz) and configure again."
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
  return()
endif()

get_filename_component(FEATURE_LINES_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(FEATURE_LINES_DOC_OUTPUT_DIR "${CMAKE_BINARY_DIR}/doc")
if(TARGET Doxygen::dot)
  set(FEATURE_LINES_HAVE_DOT YES)
else()
  set(FEATURE_LINES_HAVE_DOT NO)
endif()
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FEATURE_LINES_DOC_OUTPUT_DIR}
  COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Generating the HTML documentation in ${FEATURE_LINES_DOC_OUTPUT_DIR}/html"
  VERBATIM)
