// Generic mesh types (issue 21), second translation unit of test_generic_meshes: Polyhedron_3 with
// exact and with float coordinates, and the linear cell complex.
#include "generic_mesh_tests.h"

typedef ::testing::Types<generic_mesh_cases::Polyhedron_epeck, generic_mesh_cases::Polyhedron_float_with_ids,
                         generic_mesh_cases::Linear_cell_complex>
    Polyhedron_and_lcc_cases;
INSTANTIATE_TYPED_TEST_SUITE_P(Polyhedron_and_LCC, Generic_mesh, Polyhedron_and_lcc_cases, generic_mesh_tests::Case_name);
