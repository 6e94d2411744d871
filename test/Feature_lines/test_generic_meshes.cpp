// Generic mesh types (issue 21), first translation unit: Surface_mesh, alone, with a user
// vertex_point_map and under a Face_filtered_graph, and OpenMesh where it is found. The tests
// are in generic_mesh_tests.h; generic_meshes_polyhedron_and_lcc.cpp instantiates the others.
#include "generic_mesh_tests.h"

typedef ::testing::Types<generic_mesh_cases::Surface_mesh_epick, generic_mesh_cases::Custom_vertex_point_map,
#ifdef FEATURE_LINES_WITH_OPENMESH
                         generic_mesh_cases::OpenMesh_trimesh,
#endif
                         generic_mesh_cases::Upper_half_selection>
    Surface_mesh_and_openmesh_cases;
INSTANTIATE_TYPED_TEST_SUITE_P(Surface_mesh_and_OpenMesh, Generic_mesh, Surface_mesh_and_openmesh_cases,
                               generic_mesh_tests::Case_name);
