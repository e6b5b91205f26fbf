// A freshly built ILU that fails is rebuilt with a diagonal shift
// (Linear solver/ILU relative threshold raised to 1.02, 1.04, 1.08).
//
// The matrix is block diagonal with the nonsingular 3x3 blocks
// [[1, 1, 0], [1, 1, 1], [0, 1, 1]] (determinant -1): they are tridiagonal,
// so ILU(0) is their exact LU factorization, whose second pivot is
// 1 - 1 * 1 = 0. Unshifted, the ILU is useless (GMRES stops at a NaN or
// stagnates); with the diagonal scaled by 1.02 the pivot is
// 1.02 - 1 / 1.02 = 0.0396 and GMRES converges. The exact solution of
// A x = (1, 1, 1) per block is x = (0, 1, 0).

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/linear_algebra/linear_solver.h>

#include <cmath>
#include <iostream>
#include <string>

namespace
{
  using Vector = dealii::TrilinosWrappers::MPI::Vector;
  using Matrix = dealii::TrilinosWrappers::SparseMatrix;

  constexpr unsigned int n_blocks = 50;

  void
  make_matrix(Matrix &A, const dealii::IndexSet &owned)
  {
    const unsigned int             n = 3 * n_blocks;
    dealii::DynamicSparsityPattern dsp(n, n);
    for (unsigned int k = 0; k < n_blocks; ++k)
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          if (i + j != 2 || i == 1) // all but the (0, 2) and (2, 0) entries
            dsp.add(3 * k + i, 3 * k + j);
    A.reinit(owned, owned, dsp, MPI_COMM_WORLD);
    for (unsigned int k = 0; k < n_blocks; ++k)
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          if (i + j != 2 || i == 1)
            A.set(3 * k + i, 3 * k + j, 1.0);
    A.compress(dealii::VectorOperation::insert);
  }

  /// max |x - (0, 1, 0, 0, 1, 0, ...)|
  double
  error(const Vector &x)
  {
    double e = 0;
    for (unsigned int i = 0; i < x.size(); ++i)
      e = std::max(e, std::abs(x[i] - (i % 3 == 1 ? 1.0 : 0.0)));
    return e;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool                                     ok = true;
  auto check = [&](const std::string &what, const bool pass) {
    ok = ok && pass;
    std::cout << (pass ? "PASS " : "FAIL ") << what << std::endl;
  };

  const dealii::IndexSet owned = dealii::complete_index_set(3 * n_blocks);
  Matrix                 A;
  make_matrix(A, owned);
  Vector b(owned, MPI_COMM_WORLD), x(owned, MPI_COMM_WORLD);
  b = 1.0;

  // The breakdown itself, with Ifpack's ILU(0) as the .prm would build it
  // unshifted (so this test cannot pass with a matrix that does not break
  // the factorization).
  {
    dealii::TrilinosWrappers::PreconditionILU ilu;
    ilu.initialize(
      A, dealii::TrilinosWrappers::PreconditionILU::AdditionalData(0, 0, 1, 0));
    dealii::SolverControl       control(100, 1e-10 * b.l2_norm());
    dealii::SolverGMRES<Vector> gmres(control);
    bool                        converged = true;
    x                                     = 0;
    try
      {
        gmres.solve(A, x, b, ilu);
      }
    catch (const dealii::SolverControl::NoConvergence &)
      {
        converged = false;
      }
    std::cout << "unshifted ILU(0): " << control.last_step()
              << " GMRES iterations, |x - x_exact| = " << error(x) << std::endl;
    check("the unshifted ILU(0) fails", !converged || !(error(x) < 1e-6));
  }

  valvefsi::LinearSolverParameters p;
  p.preconditioner     = valvefsi::LinearSolverParameters::Preconditioner::ilu;
  p.ilu_fill           = 0;
  p.max_iterations     = 100;
  p.adaptive_tolerance = false;
  {
    valvefsi::LinearSolver solver(p);
    const auto             r = solver.solve(A, x, b, true, 1e-10);
    std::cout << "LinearSolver: " << r.iterations << " GMRES iterations, "
              << "shift " << solver.ilu_shift()
              << ", |x - x_exact| = " << error(x) << std::endl;
    check("converged after raising the shift", r.converged);
    check("the solution to 1e-8", error(x) < 1e-8);
    check("raised once, to 1.02",
          solver.n_shift_increases == 1 &&
            std::abs(r.raised_shift - 1.02) < 1e-14 &&
            std::abs(solver.ilu_shift() - 1.02) < 1e-14);
    check("the note names the raised threshold",
          r.newton_outcome().note.find("raised to 1.02") != std::string::npos);

    // the next solve (the preconditioner is kept) raises nothing
    const auto r2 = solver.solve(A, x, b, true, 1e-10);
    check("the next solve converges without another raise",
          r2.converged && r2.raised_shift == 0 &&
            solver.n_shift_increases == 1);
    // and a rebuild keeps the raised shift
    solver.invalidate();
    const auto r3 = solver.solve(A, x, b, true, 1e-10);
    check("a rebuild keeps the raised shift",
          r3.converged && r3.rebuilt && solver.n_shift_increases == 1 &&
            error(x) < 1e-8);
  }

  // a shift given in the .prm is used from the start
  p.ilu_rthresh = 1.05;
  {
    valvefsi::LinearSolver solver(p);
    const auto             r = solver.solve(A, x, b, true, 1e-10);
    check("ILU relative threshold = 1.05: converged without a raise",
          r.converged && solver.n_shift_increases == 0 &&
            solver.ilu_shift() == 1.05 && error(x) < 1e-8);
  }

  std::cout << (ok ? "all checks passed" : "SOME CHECKS FAILED") << std::endl;
  return ok ? 0 : 1;
}
