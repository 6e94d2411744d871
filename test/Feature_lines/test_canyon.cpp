// The Ambrosio–Tortorelli canyon solver: systems (3.10) and (3.11).
#include <CGAL/Feature_lines/canyon_function.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <Eigen/SparseLU>
#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "test_meshes.h"

namespace FL = CGAL::Feature_lines;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef Mesh::Vertex_index V;
using FL::internal::Vec3;

typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int> > > Direct_solver;

namespace {

Mesh::Property_map<V, double> scalar_map(Mesh& m, const std::string& name, double value = 0.)
{
  return m.add_property_map<V, double>(name, value).first;
}

// u0 = 1 above the plane z = 0.1, 0 below: a jump along a circle of the sphere.
Mesh::Property_map<V, double> step_measure(Mesh& m, double height = 1.)
{
  auto u0 = scalar_map(m, "v:u0");
  for(V v : m.vertices()) u0[v] = m.point(v).z() > 0.1 ? height : 0.;
  return u0;
}

// A solver that counts its factorizations and can be told to fail.
struct Counting_solver : Direct_solver
{
  std::shared_ptr<int> factorizations = std::make_shared<int>(0);
  bool fail = false;
  bool factor(const Matrix& A, NT& D)
  {
    ++*factorizations;
    return !fail && Direct_solver::factor(A, D);
  }
};

// A direct solver that can be told whether the systems are symmetric, as the default one can. Its
// copies log, for each matrix factored, whether it was declared symmetric and whether it is.
struct Symmetry_logging_solver : Direct_solver
{
  std::shared_ptr<std::vector<std::pair<bool, bool> > > log = std::make_shared<std::vector<std::pair<bool, bool> > >();
  bool symmetric = true;
  void set_symmetric(bool s) { symmetric = s; }
  bool factor(const Matrix& A, NT& D)
  {
    const Eigen::SparseMatrix<double>& a = A.eigen_object();
    const Eigen::SparseMatrix<double> transposed = a.transpose();
    log->emplace_back(symmetric, (a - transposed).norm() <= 1e-15 * a.norm());
    return Direct_solver::factor(A, D);
  }
};

} // namespace

TEST(Canyon, ConstantMeasureIsAFixedPoint)
{
  for(const auto& soup : {test_meshes::icosphere(3), test_meshes::jittered_grid(12, 0.3)}) {
    Mesh m = test_meshes::to_mesh<Mesh>(soup);
    auto u0 = scalar_map(m, "v:u0", 2.5), u = scalar_map(m, "v:u"), z = scalar_map(m, "v:z");
    for(auto disc : {FL::Smoothing_discretization::PAPER, FL::Smoothing_discretization::SYMMETRIC}) {
      FL::compute_canyon_function(m, u0, u, z, FL::parameters::number_of_iterations(10u).discretization(disc));
      for(V v : m.vertices()) {
        EXPECT_NEAR(z[v], 1., 1e-12);
        EXPECT_NEAR(u[v], 2.5, 1e-12);
      }
    }
  }
}

// (3.8) and (3.9), evaluated vertex by vertex with the operators (3.5) and (3.6), multiplied by Δt,
// for `steps` steps from u0, to `tolerance`.
template <class SmoothingSolver = Direct_solver>
void expect_steps_satisfy_the_discrete_equations(const Mesh& m, Mesh::Property_map<V, double> u0, int steps,
                                                 double tolerance = 1e-8,
                                                 const SmoothingSolver& smoothing_solver = SmoothingSolver())
{
  const double alpha = 0.2, beta = 0.5, gamma = 0.5, eps = 0.5, dt = 0.01;
  FL::Canyon_function_stepper<Mesh, SmoothingSolver, Direct_solver> stepper(
      m, u0, FL::parameters::alpha(alpha).beta(beta).gamma(gamma).epsilon(eps).time_step(dt)
                 .smoothing_solver(smoothing_solver));
  const auto& g = stepper.geometry();
  const Eigen::VectorXd c = stepper.solver().measure().col(0);
  for(int it = 0; it < steps; ++it) {
    const Eigen::VectorXd un = stepper.solver().smoothed().col(0), zn = stepper.solver().canyon();
    stepper.step();
    const Eigen::VectorXd u = stepper.solver().smoothed().col(0), z = stepper.solver().canyon();
    const Eigen::VectorXd lap_u = g.laplacian(u), lap_z = g.laplacian(z);
    const auto grad_u = g.vertex_gradients(u), grad_z = g.vertex_gradients(zn);
    double worst_u = 0., worst_z = 0.;
    for(Eigen::Index i = 0; i < u.size(); ++i) {
      const std::size_t k = std::size_t(i);
      const double ru = (u[i] - un[i]) - dt * (beta * (zn[i] * zn[i] * lap_u[i] + 2 * zn[i] * grad_z[k].dot(grad_u[k])) -
                                               gamma * (u[i] - c[i]));
      const double rz = (z[i] - zn[i]) - dt * (alpha * (eps * lap_z[i] + (1 - z[i]) / eps) -
                                               beta * grad_u[k].squaredNorm() * z[i]);
      worst_u = (std::max)(worst_u, std::abs(ru));
      worst_z = (std::max)(worst_z, std::abs(rz));
    }
    EXPECT_LT(worst_u, tolerance) << "iteration " << it;
    EXPECT_LT(worst_z, tolerance) << "iteration " << it;
    EXPECT_GT((z - zn).cwiseAbs().maxCoeff(), 1e-4); // the step did something
  }
}

TEST(Canyon, EachStepSatisfiesTheDiscreteEquations)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::torus(30, 14));
  auto u0 = scalar_map(m, "v:u0");
  for(V v : m.vertices()) u0[v] = std::sin(4 * m.point(v).x()) + (m.point(v).z() > 0 ? 1. : 0.);
  expect_steps_satisfy_the_discrete_equations(m, u0, 4);
}

// z starts at 1, so that the first u-system (3.10), times the vertex areas, is symmetric: a solver that
// can be told so is told so for it, and the solution still satisfies (3.8); the next systems have the
// coupling term and are declared non-symmetric.
TEST(Canyon, FirstSmoothingSystemIsSymmetricAndSolvesTheDiscreteEquations)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::torus(30, 14));
  auto u0 = scalar_map(m, "v:u0");
  for(V v : m.vertices()) u0[v] = std::sin(4 * m.point(v).x()) + (m.point(v).z() > 0 ? 1. : 0.);
  Symmetry_logging_solver solver;
  expect_steps_satisfy_the_discrete_equations(m, u0, 3, 1e-8, solver);
  const std::vector<std::pair<bool, bool> > expected = {{true, true}, {false, false}, {false, false}};
  EXPECT_EQ(*solver.log, expected); // (declared symmetric, is symmetric) for each u-system
}

// A vertex of valence above 65534 has a matrix row too long for the 16-bit offsets of the assembly,
// which then keeps int positions: the same equations hold (to the rounding of the apex's sums of 65600
// terms, 5e-8 with either layout; an entry at a wrong position leaves residuals above 1e-3).
TEST(Canyon, VertexOfHugeValenceGivesTheSameEquations)
{
  const int n = 65600;
  Mesh m;
  const V apex = m.add_vertex(K::Point_3(0, 0, 0.3));
  std::vector<V> rim;
  for(int k = 0; k < n; ++k) {
    const double a = 2 * CGAL_PI * k / n;
    rim.push_back(m.add_vertex(K::Point_3(std::cos(a), std::sin(a), 0)));
  }
  for(int k = 0; k < n; ++k) m.add_face(apex, rim[std::size_t(k)], rim[std::size_t((k + 1) % n)]);
  auto u0 = scalar_map(m, "v:u0");
  for(V v : m.vertices()) u0[v] = m.point(v).y() > 0 ? 1. : 0.;
  expect_steps_satisfy_the_discrete_equations(m, u0, 1, 1e-6);
}

TEST(Canyon, DefaultIterativeSolversReachTheDirectSolution)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(4));
  auto u0 = step_measure(m);
  auto np = FL::parameters::measure_scale(14.).number_of_iterations(10u);
  FL::Canyon_function_stepper<Mesh> iterative(m, u0, np);
  FL::Canyon_function_stepper<Mesh, Direct_solver, Direct_solver> direct(m, u0, np);
  for(int i = 0; i < 10; ++i) { iterative.step(); direct.step(); }
  // A relative residual of `tolerance` per solve; both systems are well conditioned (small Δt), so
  // after 10 iterations the error stays within 100 tolerances.
  const double tolerance = FL::Adaptive_sparse_solver().tolerance();
  EXPECT_LT((iterative.solver().canyon() - direct.solver().canyon()).cwiseAbs().maxCoeff(), 100 * tolerance);
  const double u_max = direct.solver().smoothed().cwiseAbs().maxCoeff();
  EXPECT_LT((iterative.solver().smoothed() - direct.solver().smoothed()).cwiseAbs().maxCoeff(), 100 * tolerance * u_max);
}

TEST(Canyon, AdaptiveSolverFallsBackToAFactorizationWhenKrylovStalls)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(3));
  auto u0 = step_measure(m);
  FL::Adaptive_sparse_solver stalling;
  stalling.set_max_krylov_iterations(1); // forces the switch at the first solve
  stalling.set_tolerance(1e-14);
  FL::Adaptive_sparse_solver precise; // z to 1e-12, so that the comparison measures the u fallback
  precise.set_tolerance(1e-12);
  auto np = FL::parameters::measure_scale(14.).beta(50.);
  FL::Canyon_function_stepper<Mesh, FL::Adaptive_sparse_solver, FL::Adaptive_sparse_solver> adaptive(
      m, u0, np.smoothing_solver(stalling).canyon_solver(precise));
  FL::Canyon_function_stepper<Mesh, Direct_solver, Direct_solver> direct(m, u0, np);
  for(int i = 0; i < 5; ++i) { adaptive.step(); direct.step(); }
  EXPECT_TRUE(stalling.uses_direct_solver()); // one iteration of the incompletely factorized BiCGSTAB is not enough either
  EXPECT_FALSE(stalling.is_symmetric()); // told by the PAPER u-system: SparseLU, not LDLT
  const double u_max = direct.solver().smoothed().cwiseAbs().maxCoeff();
  EXPECT_LT((adaptive.solver().smoothed() - direct.solver().smoothed()).cwiseAbs().maxCoeff(), 1e-8 * u_max);
  EXPECT_LT((adaptive.solver().canyon() - direct.solver().canyon()).cwiseAbs().maxCoeff(), 1e-6);
}

// Copies of one solver serve both systems and share their state: each system tells it its symmetry
// before its solve, so that the complete factorization of the non-symmetric u-systems is an LU, not an
// LDLT of their lower triangle.
TEST(Canyon, OneAdaptiveSolverForBothSystemsFactorizesEachAsItIs)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(3));
  auto u0 = step_measure(m);
  FL::Adaptive_sparse_solver shared;
  shared.set_max_krylov_iterations(1); // the complete factorization from the first solve on
  shared.set_tolerance(1e-14);
  auto np = FL::parameters::measure_scale(14.).beta(50.);
  FL::Canyon_function_stepper<Mesh, FL::Adaptive_sparse_solver, FL::Adaptive_sparse_solver> one(
      m, u0, np.sparse_linear_solver(shared));
  FL::Canyon_function_stepper<Mesh, Direct_solver, Direct_solver> direct(m, u0, np);
  for(int i = 0; i < 5; ++i) { one.step(); direct.step(); }
  EXPECT_TRUE(shared.uses_direct_solver());
  const double u_max = direct.solver().smoothed().cwiseAbs().maxCoeff();
  EXPECT_LT((one.solver().smoothed() - direct.solver().smoothed()).cwiseAbs().maxCoeff(), 1e-8 * u_max);
  EXPECT_LT((one.solver().canyon() - direct.solver().canyon()).cwiseAbs().maxCoeff(), 1e-6);
}

// The n x n tridiagonal matrix with `diagonal` on its diagonal and -1 beside it: a path graph's
// Laplacian shifted by diagonal - 2.
Eigen::SparseMatrix<double> shifted_path_laplacian(int n, double diagonal)
{
  Eigen::SparseMatrix<double> a(n, n);
  std::vector<Eigen::Triplet<double> > t;
  for(int i = 0; i < n; ++i) {
    t.emplace_back(i, i, diagonal);
    if(i + 1 < n) { t.emplace_back(i, i + 1, -1.); t.emplace_back(i + 1, i, -1.); }
  }
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// A path graph's Laplacian, barely shifted: its condition number (~1e6) keeps Jacobi-preconditioned
// Krylov methods far from 1e-10 within 200 iterations, while its LU factors have no fill-in, so that the
// incomplete factorization is nearly exact.
TEST(Canyon, AdaptiveSolverTakesTheIncompleteFactorizationWhereJacobiStalls)
{
  const int n = 20000;
  const Eigen::SparseMatrix<double> a = shifted_path_laplacian(n, 2.00001);
  // A new matrix in the same pattern: the factors of the old one may be kept, the solution is the new one's.
  Eigen::SparseMatrix<double> a2 = a;
  for(int i = 0; i < n; ++i) a2.coeffRef(i, i) = 2.2 + 1e-5 * i;
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 2);
  for(bool symmetric : {true, false}) {
    FL::Adaptive_sparse_solver solver;
    solver.set_symmetric(symmetric);
    solver.set_tolerance(1e-10);
    auto expect_solution = [&](const Eigen::SparseMatrix<double>& m) {
      const FL::Adaptive_sparse_solver::Matrix M(m);
      Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, 2);
      double d;
      ASSERT_TRUE(solver.factor(M, d));
      ASSERT_TRUE(solver.solve_columns(b, x));
      for(int c = 0; c < 2; ++c) EXPECT_LE((b.col(c) - m * x.col(c)).norm(), 1e-10 * b.col(c).norm()) << symmetric;
      EXPECT_TRUE(solver.uses_factorization());
      EXPECT_FALSE(solver.uses_direct_solver()); // the incomplete factorization converged
    };
    expect_solution(a);
    expect_solution(a); // starts with the incomplete factorization
    expect_solution(a2);
  }
}

// The default u-solver stops at a relative residual of 1e-4 (u reaches z only through |∇u|²), the
// z-solver at 1e-5; a solve with each reaches its own tolerance and the looser one takes fewer iterations.
TEST(Canyon, DefaultSmoothingSolverStopsAtALooserToleranceThanTheCanyonSolver)
{
  FL::Default_smoothing_solver u_solver;
  FL::Default_canyon_solver z_solver;
  EXPECT_EQ(u_solver.tolerance(), 1e-4);
  EXPECT_EQ(z_solver.tolerance(), 1e-5);
  const int n = 2000;
  const Eigen::SparseMatrix<double> a = shifted_path_laplacian(n, 2.5); // condition number ~9
  const FL::Adaptive_sparse_solver::Matrix M(a);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 1);
  std::size_t krylov[2];
  int k = 0;
  for(FL::Adaptive_sparse_solver* solver : {static_cast<FL::Adaptive_sparse_solver*>(&u_solver), &z_solver}) {
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, 1);
    double d;
    ASSERT_TRUE(solver->factor(M, d));
    ASSERT_TRUE(solver->solve_columns(b, x));
    EXPECT_LE((b - a * x).norm(), solver->tolerance() * b.norm());
    EXPECT_FALSE(solver->uses_factorization());
    krylov[k++] = solver->krylov_iterations();
  }
  EXPECT_LT(krylov[0], krylov[1]);
}

// A sparse n x n matrix with the 1-ring-like pattern of a path graph plus random long links,
// diagonally dominant; symmetric if asked.
Eigen::SparseMatrix<double> random_system(int n, bool symmetric, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> off(-1., 0.);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<Eigen::Triplet<double> > t;
  std::vector<double> row_sum(std::size_t(n), 0.);
  auto link = [&](int i, int j) {
    const double a = off(rng), b = symmetric ? a : off(rng);
    t.emplace_back(i, j, a);
    t.emplace_back(j, i, b);
    row_sum[std::size_t(i)] -= a;
    row_sum[std::size_t(j)] -= b;
  };
  for(int i = 0; i + 1 < n; ++i) link(i, i + 1);
  for(int k = 0; k < n; ++k) {
    const int i = pick(rng), j = pick(rng);
    if(i != j) link(i, j);
  }
  for(int i = 0; i < n; ++i) t.emplace_back(i, i, 1.1 * row_sum[std::size_t(i)] + 0.1);
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

TEST(Canyon, BlockKrylovSolvesEveryColumnToTheTolerance)
{
  for(bool symmetric : {true, false}) {
    const int n = 5000; // several parallel blocks
    const Eigen::SparseMatrix<double> a = random_system(n, symmetric, 7);
    Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3), x = Eigen::MatrixXd::Random(n, 3);
    b.col(1).setZero(); // solution 0, whatever the guess
    FL::internal::Csr_matrix csr;
    csr.assign(a);
    FL::internal::Block_krylov krylov;
    // Work vectors in double (1e-10) and in single precision (the default 1e-5): either way the true
    // residual, computed here in double, meets the tolerance.
    const Eigen::MatrixXd guess = x;
    for(double tolerance : {1e-10, 1e-5}) {
      x = guess;
      const bool ok = symmetric ? krylov.conjugate_gradient(csr, b, x, tolerance, 500)
                                : krylov.bicgstab(csr, b, x, tolerance, 500);
      ASSERT_TRUE(ok) << (symmetric ? "CG" : "BiCGSTAB") << " to " << tolerance;
      for(int c = 0; c < 3; ++c) {
        const double r = (b.col(c) - a * x.col(c)).norm();
        EXPECT_LE(r, tolerance * b.col(c).norm() + 1e-300)
            << "column " << c << (symmetric ? " CG" : " BiCGSTAB") << " to " << tolerance;
      }
      EXPECT_EQ(x.col(1).cwiseAbs().maxCoeff(), 0.);
    }
    // A matrix not in compressed form gives the same operator.
    Eigen::SparseMatrix<double> loose = a;
    loose.uncompress();
    FL::internal::Csr_matrix csr_loose;
    csr_loose.assign(loose);
    for(Eigen::Index i = 0; i < n; i += 997) EXPECT_EQ(csr_loose.row_times(i, x, 0), csr.row_times(i, x, 0));
    // The product of a row with all columns at once (the solvers' passes) gives each column's bits.
    for(Eigen::Index k = 1; k <= 5; ++k) {
      const Eigen::MatrixXd xk = Eigen::MatrixXd::Random(n, k);
      std::vector<double> all(static_cast<std::size_t>(k));
      for(Eigen::Index i = 0; i < n; i += 499) {
        csr.row_times_all(i, xk, all.data());
        for(Eigen::Index c = 0; c < k; ++c) EXPECT_EQ(all[std::size_t(c)], csr.row_times(i, xk, c)) << k << " columns";
      }
      // The preconditioned product is that of the stored vector D^-1 x.
      Eigen::MatrixXd scaled = xk;
      for(Eigen::Index i = 0; i < n; ++i) scaled.row(i) *= csr.inverse_diagonal(i);
      for(Eigen::Index i = 0; i < n; i += 499) {
        csr.row_times_all<true>(i, xk, all.data());
        for(Eigen::Index c = 0; c < k; ++c)
          EXPECT_EQ(all[std::size_t(c)], csr.row_times(i, scaled, c)) << k << " columns, preconditioned";
      }
    }
    // Too few iterations: reported, not returned as converged.
    Eigen::MatrixXd y = Eigen::MatrixXd::Zero(n, 3);
    EXPECT_FALSE(symmetric ? krylov.conjugate_gradient(csr, b, y, 1e-14, 1) : krylov.bicgstab(csr, b, y, 1e-14, 1));
  }
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(Canyon, SameResultWithOneAndSeveralThreads)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(5)); // ~10K vertices: several blocks
  auto u0 = step_measure(m);
  auto run = [&](int threads) {
    Eigen::VectorXd z;
    tbb::task_arena(threads).execute([&] {
      FL::Canyon_function_stepper<Mesh> stepper(m, u0, FL::parameters::measure_scale(14.));
      for(int i = 0; i < 5; ++i) stepper.step();
      z = stepper.solver().canyon();
    });
    return z;
  };
  const Eigen::VectorXd one = run(1), two = run(2);
  EXPECT_EQ((one - two).cwiseAbs().maxCoeff(), 0.); // bit for bit
}
#endif

TEST(Canyon, ScaledZMatrixIsSymmetricAndDiagonallyDominant_SymmetricUMatrixIsSPD)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(2));
  auto u0 = step_measure(m);
  FL::Canyon_function_stepper<Mesh> stepper(m, u0, FL::parameters::measure_scale(14.).discretization(FL::Smoothing_discretization::SYMMETRIC));
  for(int i = 0; i < 3; ++i) stepper.step();
  const Eigen::MatrixXd Z = Eigen::MatrixXd(stepper.solver().z_matrix());
  const Eigen::MatrixXd U = Eigen::MatrixXd(stepper.solver().u_matrix());
  EXPECT_LT((Z - Z.transpose()).cwiseAbs().maxCoeff(), 1e-15 * Z.cwiseAbs().maxCoeff());
  for(Eigen::Index i = 0; i < Z.rows(); ++i) {
    const double off = Z.row(i).cwiseAbs().sum() - std::abs(Z(i, i));
    EXPECT_GT(Z(i, i), off);
  }
  EXPECT_LT((U - U.transpose()).cwiseAbs().maxCoeff(), 1e-15 * U.cwiseAbs().maxCoeff());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(U);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.);
  // The paper's u-matrix is not symmetric once z varies.
  FL::Canyon_function_stepper<Mesh> paper(m, u0, FL::parameters::measure_scale(14.));
  for(int i = 0; i < 3; ++i) paper.step();
  const Eigen::MatrixXd P = Eigen::MatrixXd(paper.solver().u_matrix());
  EXPECT_GT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Canyon, StepMeasureGivesACanyonAlongTheJumpAndKeepsTheJump)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(5));
  auto u0 = step_measure(m);
  auto u = scalar_map(m, "v:u"), z = scalar_map(m, "v:z");
  const double h = FL::internal::Discrete_geometry<Mesh>(m, get(CGAL::vertex_point, m)).mean_edge_length;
  for(auto disc : {FL::Smoothing_discretization::PAPER, FL::Smoothing_discretization::SYMMETRIC}) {
    // A 0/1 jump acts like a crease once scaled to curvature units (about 1/edge_length_unit).
    FL::compute_canyon_function(m, u0, u, z, FL::parameters::measure_scale(14.).discretization(disc));
    std::size_t on_jump = 0, far = 0;
    for(V v : m.vertices()) {
      bool touches_jump = false; // an endpoint of an edge across the cut
      for(V w : CGAL::vertices_around_target(m.halfedge(v), m)) touches_jump |= u0[w] != u0[v];
      if(touches_jump) { ++on_jump; EXPECT_LT(z[v], 0.2); }
      if(std::abs(m.point(v).z() - 0.1) > 6 * h) { ++far; EXPECT_GT(z[v], 0.9); EXPECT_NEAR(u[v], u0[v], 0.02); }
    }
    EXPECT_GT(on_jump, 200u);
    EXPECT_GT(far, 5000u);
  }
}

TEST(Canyon, InvariantToUniformScalingAndVertexOrder)
{
  auto soup = test_meshes::icosphere(3);
  Mesh a = test_meshes::to_mesh<Mesh>(soup);
  auto scaled = soup;
  for(auto& p : scaled.points) for(double& x : p) x = 250. * x - 3.;
  // a random permutation of the vertices
  std::vector<std::size_t> perm(soup.points.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(7));
  test_meshes::Soup shuffled = scaled;
  for(std::size_t i = 0; i < perm.size(); ++i) shuffled.points[perm[i]] = scaled.points[i];
  for(auto& t : shuffled.triangles) for(auto& v : t) v = perm[v];
  Mesh b = test_meshes::to_mesh<Mesh>(shuffled);
  auto ua = step_measure(a), ub = scalar_map(b, "v:u0");
  for(std::size_t i = 0; i < perm.size(); ++i) ub[V(perm[i])] = ua[V(i)];
  auto za = scalar_map(a, "v:z"), zb = scalar_map(b, "v:z"), sa = scalar_map(a, "v:u"), sb = scalar_map(b, "v:u");
  FL::compute_canyon_function(a, ua, sa, za, FL::parameters::measure_scale(14.));
  FL::compute_canyon_function(b, ub, sb, zb, FL::parameters::measure_scale(14.));
  double worst = 0., lowest = 1.;
  for(std::size_t i = 0; i < perm.size(); ++i) {
    worst = (std::max)(worst, std::abs(za[V(i)] - zb[V(perm[i])]));
    lowest = (std::min)(lowest, za[V(i)]);
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(lowest, 0.5); // there is a canyon to compare
}

TEST(Canyon, SurfaceMeshAndPolyhedronAgree)
{
  const auto soup = test_meshes::torus(24, 12);
  Mesh sm = test_meshes::to_mesh<Mesh>(soup);
  Polyhedron ph = test_meshes::to_mesh<Polyhedron>(soup);
  auto u0 = scalar_map(sm, "v:u0"), u = scalar_map(sm, "v:u"), z = scalar_map(sm, "v:z");
  for(V v : sm.vertices()) u0[v] = sm.point(v).x() > 0.3 ? 1. : 0.;
  auto pu0 = get(CGAL::dynamic_vertex_property_t<double>(), ph);
  auto pu = get(CGAL::dynamic_vertex_property_t<double>(), ph);
  auto pz = get(CGAL::dynamic_vertex_property_t<double>(), ph);
  for(auto v : vertices(ph)) put(pu0, v, v->point().x() > 0.3 ? 1. : 0.);
  FL::compute_canyon_function(sm, u0, u, z, FL::parameters::measure_scale(14.));
  FL::compute_canyon_function(ph, pu0, pu, pz, FL::parameters::measure_scale(14.));
  auto it = vertices(ph).begin();
  for(V v : sm.vertices()) {
    EXPECT_NEAR(z[v], get(pz, *it), 1e-9);
    EXPECT_NEAR(u[v], get(pu, *it), 1e-9);
    ++it;
  }
}

TEST(Canyon, VectorMeasureWithOneChannelEqualsTheScalarMeasure)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(3));
  auto u0 = step_measure(m);
  auto v0 = m.add_property_map<V, K::Vector_3>("v:v0").first;
  auto vu = m.add_property_map<V, K::Vector_3>("v:vu").first;
  for(V v : m.vertices()) v0[v] = K::Vector_3(0., u0[v], 0.);
  auto u = scalar_map(m, "v:u"), z = scalar_map(m, "v:z"), zv = scalar_map(m, "v:zv");
  FL::compute_canyon_function(m, u0, u, z, FL::parameters::measure_scale(14.));
  FL::compute_canyon_function(m, v0, vu, zv, FL::parameters::measure_scale(14.));
  for(V v : m.vertices()) {
    EXPECT_NEAR(z[v], zv[v], 1e-9);
    EXPECT_NEAR(u[v], vu[v].y(), 1e-9);
    EXPECT_EQ(vu[v].x(), 0.);
  }
}

TEST(Canyon, UserSolverIsUsedAndVisitorStops)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(2));
  auto u0 = step_measure(m);
  auto u = scalar_map(m, "v:u"), z = scalar_map(m, "v:z");
  Counting_solver solver;
  std::size_t calls = 0;
  const std::size_t done = FL::compute_canyon_function(m, u0, u, z,
      FL::parameters::sparse_linear_solver(solver).number_of_iterations(50u)
          .visitor([&](std::size_t k, double change) { ++calls; EXPECT_GE(change, 0.); return k < 3; }));
  EXPECT_EQ(done, 3u);
  EXPECT_EQ(calls, 3u);
  EXPECT_EQ(*solver.factorizations, 6); // copies share the counter: u and z, three iterations each
}

TEST(Canyon, ConvergenceToleranceStops)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(2));
  auto u0 = step_measure(m);
  auto u = scalar_map(m, "v:u"), z = scalar_map(m, "v:z");
  std::vector<double> changes;
  const std::size_t done = FL::compute_canyon_function(m, u0, u, z,
      FL::parameters::measure_scale(14.).number_of_iterations(1000u).convergence_tolerance(1e-3)
          .visitor([&](std::size_t, double c) { changes.push_back(c); return true; }));
  EXPECT_LT(done, 1000u);
  EXPECT_LE(changes.back(), 1e-3);
  for(std::size_t i = 0; i + 1 < changes.size(); ++i) EXPECT_GT(changes[i], 1e-3);
}

TEST(Canyon, BadParametersAreRejected)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(1));
  auto u0 = step_measure(m);
  auto u = scalar_map(m, "v:u"), z = scalar_map(m, "v:z");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for(double bad : {0., -1., nan, std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::alpha(bad)), std::invalid_argument);
    EXPECT_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::beta(bad)), std::invalid_argument);
    EXPECT_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::gamma(bad)), std::invalid_argument);
    EXPECT_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::epsilon(bad)), std::invalid_argument);
    EXPECT_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::time_step(bad)), std::invalid_argument);
  }
  EXPECT_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::edge_length_unit(-1.)), std::invalid_argument);
  EXPECT_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::convergence_tolerance(nan)), std::invalid_argument);
  u0[*m.vertices().begin()] = nan;
  try {
    FL::compute_canyon_function(m, u0, u, z);
    FAIL() << "a NaN measure was accepted";
  } catch(const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos);
  }
}

TEST(Canyon, SolverFailureIsReportedNotReturnedAsNaN)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(1));
  auto u0 = step_measure(m);
  auto u = scalar_map(m, "v:u", -7.), z = scalar_map(m, "v:z", -7.);
  Counting_solver failing;
  failing.fail = true;
  EXPECT_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::sparse_linear_solver(failing)), std::runtime_error);
  for(V v : m.vertices()) EXPECT_EQ(z[v], -7.); // nothing written
}

TEST(Canyon, SymmetricSolverIsRefusedForThePaperSystem)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(1));
  auto u0 = step_measure(m);
  auto u = scalar_map(m, "v:u"), z = scalar_map(m, "v:z");
  typedef CGAL::Eigen_solver_traits<Eigen::ConjugateGradient<Eigen::SparseMatrix<double> > > Symmetric_only;
  EXPECT_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::smoothing_solver(Symmetric_only())), std::invalid_argument);
  EXPECT_NO_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::smoothing_solver(Symmetric_only())
                                                  .discretization(FL::Smoothing_discretization::SYMMETRIC)));
}

TEST(Canyon, IsolatedVertexKeepsZOne)
{
  Mesh m = test_meshes::to_mesh<Mesh>(test_meshes::icosphere(2));
  const V isolated = m.add_vertex(K::Point_3(3., 3., 3.)); // referenced by no face
  auto u0 = step_measure(m), u = scalar_map(m, "v:u"), z = scalar_map(m, "v:z");
  ASSERT_NO_THROW(FL::compute_canyon_function(m, u0, u, z, FL::parameters::measure_scale(14.)));
  for(V v : m.vertices()) EXPECT_TRUE(std::isfinite(z[v]));
  EXPECT_EQ(z[isolated], 1.);
}

TEST(Canyon, ZeroAreaTriangleGivesFiniteValues)
{
  auto soup = test_meshes::jittered_grid(6, 0.2);
  soup.points.push_back({0.5, -0.5, 0.});
  soup.points.push_back({1.5, -0.5, 0.});
  soup.points.push_back({2.5, -0.5, 0.});
  const std::size_t n = soup.points.size();
  soup.triangles.push_back({n - 3, n - 2, n - 1});
  Mesh m = test_meshes::to_mesh<Mesh>(soup);
  auto u0 = scalar_map(m, "v:u0"), u = scalar_map(m, "v:u"), z = scalar_map(m, "v:z");
  for(V v : m.vertices()) u0[v] = m.point(v).x() > 0.5 ? 1. : 0.;
  FL::compute_canyon_function(m, u0, u, z, FL::parameters::measure_scale(14.));
  for(V v : m.vertices()) { EXPECT_TRUE(std::isfinite(z[v])); EXPECT_TRUE(std::isfinite(u[v])); }
  EXPECT_EQ(z[V(n - 1)], 1.); // documented: a vertex without area keeps z = 1
}
