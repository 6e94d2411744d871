# Each example is a small program quoted by the manual; ctest runs each one.
set(FEATURE_LINES_EXAMPLES
    feature_lines              # the command-line tool
    sharp_features_SM          # CAD creases, Surface_mesh (CGAL's fandisk.off)
    sharp_features_Polyhedron  # the same with Polyhedron_3 and a dynamic property map
    contours_for_camera        # contours and view-alignment lines (CGAL's dino.off)
    user_scalar_field          # a user field through vertex_measure_map (self-contained)
    colour_edges               # lightness of PLY vertex colours (self-contained)
    canyon_stepper)            # Canyon_function_stepper + extract_valley_lines (CGAL's fandisk.off)
foreach(e ${FEATURE_LINES_EXAMPLES})
  add_executable(${e} ${e}.cpp)
  target_link_libraries(${e} PRIVATE CGAL::Feature_lines)
  target_compile_definitions(${e} PRIVATE FEATURE_LINES_DATA_DIR="${FEATURE_LINES_DATA_DIR}")
endforeach()
# The examples link the instances of the pipeline and of its shared stages (see the top-level CMakeLists.txt).
foreach(e ${FEATURE_LINES_EXAMPLES})
  feature_lines_use_instances(${e})
endforeach()
install(TARGETS feature_lines RUNTIME DESTINATION bin)
if(FEATURE_LINES_SANITIZE)
  # CGAL 5.5's OFF reader converts a negative face index from double to an unsigned size (undefined
  # behaviour that UBSan aborts on) before the tool can reject the file, which it does cleanly (tested).
  target_compile_options(feature_lines PRIVATE -fno-sanitize=float-cast-overflow)
endif()

if(BUILD_TESTING)
  # Examples that build their input in code run everywhere.
  foreach(e user_scalar_field colour_edges)
    add_test(NAME example_${e} COMMAND ${e} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
  # The tool reads the colours of the PLY that colour_edges writes (regression: vertex colours of PLY input).
  add_test(NAME example_feature_lines_lightness_ply
           COMMAND feature_lines painted_sphere.ply --measure lightness -o painted_sphere.polylines.txt --quiet
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_feature_lines_lightness_ply PROPERTIES DEPENDS example_colour_edges)
  # The others read CGAL's data set by default.
  if(FEATURE_LINES_DATA_DIR)
    add_test(NAME example_feature_lines_fandisk
             COMMAND feature_lines ${FEATURE_LINES_DATA_DIR}/meshes/fandisk.off
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    foreach(e sharp_features_SM sharp_features_Polyhedron contours_for_camera canyon_stepper)
      add_test(NAME example_${e} COMMAND ${e} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    endforeach()
    # Both write fandisk.polylines.txt in the same folder.
    set_tests_properties(example_feature_lines_fandisk example_sharp_features_SM
                         PROPERTIES RESOURCE_LOCK fandisk_polylines)
  endif()
endif()

# The lines protected in a Mesh_3 mesh (CGAL's fandisk.off).
add_executable(protect_feature_lines_mesh_3 protect_feature_lines_mesh_3.cpp)
target_link_libraries(protect_feature_lines_mesh_3 PRIVATE CGAL::Feature_lines)
target_compile_definitions(protect_feature_lines_mesh_3 PRIVATE FEATURE_LINES_DATA_DIR="${FEATURE_LINES_DATA_DIR}")
feature_lines_use_instances(protect_feature_lines_mesh_3)
if(BUILD_TESTING AND FEATURE_LINES_DATA_DIR)
  add_test(NAME example_protect_feature_lines_mesh_3 COMMAND protect_feature_lines_mesh_3
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

# Features of a selected region (Face_filtered_graph) and of an OpenMesh mesh (where OpenMesh is found).
add_executable(features_of_a_region features_of_a_region.cpp)
target_link_libraries(features_of_a_region PRIVATE CGAL::Feature_lines)
target_compile_definitions(features_of_a_region PRIVATE FEATURE_LINES_DATA_DIR="${FEATURE_LINES_DATA_DIR}")
feature_lines_use_instances(features_of_a_region)
find_package(OpenMesh CONFIG QUIET)
if(TARGET OpenMeshCore)
  add_executable(openmesh_feature_lines openmesh_feature_lines.cpp)
  target_link_libraries(openmesh_feature_lines PRIVATE CGAL::Feature_lines OpenMeshCore)
  target_compile_definitions(openmesh_feature_lines PRIVATE FEATURE_LINES_DATA_DIR="${FEATURE_LINES_DATA_DIR}")
  feature_lines_use_instances(openmesh_feature_lines)
endif()
if(BUILD_TESTING AND FEATURE_LINES_DATA_DIR)
  add_test(NAME example_features_of_a_region COMMAND features_of_a_region WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(TARGET openmesh_feature_lines)
    add_test(NAME example_openmesh_feature_lines COMMAND openmesh_feature_lines WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endif()
