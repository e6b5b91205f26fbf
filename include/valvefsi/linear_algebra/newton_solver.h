#ifndef valvefsi_linear_algebra_newton_solver_h
#define valvefsi_linear_algebra_newton_solver_h

#include <valvefsi/core/component.h>
#include <valvefsi/linear_algebra/forcing_term.h>
#include <valvefsi/linear_algebra/newton_parameters.h>
#include <valvefsi/linear_algebra/newton_problem.h>

#include <ostream>

namespace valvefsi
{
  /**
   * The Newton iteration every physics uses (fluid, wall, shell) for
   * R(x) = 0, with the problem behind the NewtonProblem interface:
   *
   *   r = |R(x_0)| (with the Jacobian)
   *   for k = 0, 1, ...
   *     stop: r is not a number (diverged), r <= max(Absolute tolerance,
   *           Relative tolerance * reference) and the problem's constraints
   *           hold (converged), k = Maximum iterations (not converged)
   *     assemble the Jacobian again if due (Jacobian update)
   *     solve J dx = -R to the forcing term's tolerance
   *     backtracking line search: x = x_k + alpha dx with alpha = 1, 1/2,
   *       ... until |R(x)| < (1 - 1e-4 alpha) r or Maximum line search
   *       steps halvings
   *     stop: |R(x)| > 1e12 * reference (diverged)
   *
   * The reference of the relative tolerance and of the divergence test is
   * the initial residual unless the problem says otherwise
   * (NewtonProblem::reference_norm(); the shell, whose initial residual may
   * be zero while a prescribed displacement is not yet reached, measures
   * both against the magnitude of its forces). The
   * Jacobian update follows NewtonParameters::JacobianUpdate: a new
   * Jacobian in every iteration, only the first one of a solve, or
   * (adaptive) whenever the last iteration reduced the residual by less
   * than the Jacobian reuse factor; 'lagged' also starts a solve with the
   * problem's last Jacobian when NewtonProblem::jacobian_reusable().
   *
   * The SolveReport counts the updates (nonlinear iterations) and the
   * linear iterations; a step is accepted if converged, or if it reached
   * the maximum without diverging and Accept unconverged steps is set.
   */
  class NewtonSolver
  {
  public:
    /**
     * @p forcing gives the linear tolerance of each iteration (the default:
     * exact solves); with @p log, a line per iteration is written there.
     */
    explicit NewtonSolver(const NewtonParameters &params,
                          const ForcingTerm      &forcing = ForcingTerm(),
                          std::ostream           *log     = nullptr);

    /// Run the iteration from the problem's current iterate.
    SolveReport
    solve(NewtonProblem &problem) const;

    /// The residual growth (relative to the reference norm) taken as
    /// divergence.
    static constexpr double divergence_growth = 1e12;

  private:
    /// Whether iteration @p iteration > 0 assembles a new Jacobian, given
    /// the residual norms of this and the previous iterate.
    bool
    jacobian_due(const double residual, const double previous_residual) const;

    /**
     * The backtracking line search along the update of the last
     * solve_for_update() from the current iterate with residual norm
     * @p residual: returns the residual norm of the accepted iterate and its
     * step length in @p alpha.
     */
    double
    line_search(NewtonProblem &problem,
                const double   residual,
                double        &alpha) const;

    const NewtonParameters params;
    const ForcingTerm      forcing;
    std::ostream          *log;
  };
} // namespace valvefsi

#endif
