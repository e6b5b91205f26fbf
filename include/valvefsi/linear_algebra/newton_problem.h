#ifndef valvefsi_linear_algebra_newton_problem_h
#define valvefsi_linear_algebra_newton_problem_h

#include <string>

namespace valvefsi
{
  /**
   * What NewtonSolver needs of a discrete nonlinear problem R(x) = 0: the
   * physics (fluid, wall, shell) implements it, usually as a small adapter
   * around its solver, and keeps its vectors, matrices and linear solvers
   * to itself. The Newton solver sees only norms and decides when to
   * evaluate what.
   *
   * The iterate, the update and the saved iterate live in the problem. One
   * Newton iteration calls, in this order:
   *  - residual(true) if a new Jacobian is due (the current residual is
   *    assembled again with it),
   *  - solve_for_update(): J dx = -R with the last assembled J and R,
   *  - save_iterate(), then for the line search set_iterate(alpha) and
   *    residual(false) for alpha = 1, 1/2, 1/4, ... until one is accepted.
   * The first residual, at the initial iterate, is evaluated with the
   * Jacobian, unless Jacobian update is 'lagged' and jacobian_reusable().
   */
  class NewtonProblem
  {
  public:
    /// The outcome of solve_for_update().
    struct LinearSolve
    {
      /// iterations of an iterative solver (1 for a direct solve)
      unsigned int iterations = 0;
      /// false: the iterative solver stopped at its maximum; the update is
      /// used anyway (an inexact Newton step)
      bool converged = true;
      /// appended to the verbose report line, e.g. " (new preconditioner)"
      std::string note;
      /// not empty: no update could be computed (e.g. a singular matrix);
      /// the Newton iteration stops as diverged with this message
      std::string failure;
    };

    virtual ~NewtonProblem() = default;

    /// The name in messages ("fluid": "fluid Newton did not converge").
    virtual std::string
    name() const = 0;

    /**
     * Evaluate the residual at the current iterate, and the Jacobian there
     * if @p with_jacobian; return the l2 norm of the residual.
     */
    virtual double
    residual(const bool with_jacobian) = 0;

    /**
     * true: every residual is evaluated together with its Jacobian (the
     * line search then passes true, and no second assembly at the same
     * iterate follows). For problems whose residual and tangent come out
     * of one pass: the shell with its contact search, and the fluid with
     * the matrix-free Jacobian (each residual stores the linearization its
     * operator applies). Jacobian update has no effect for them.
     */
    virtual bool
    jacobian_with_every_residual() const
    {
      return false;
    }

    /**
     * Whether the Jacobian of the last evaluation may serve the first
     * iteration of this solve ('lagged'): the problem knows whether it is
     * still the derivative of the same equations at a nearby iterate (e.g.
     * the same step size and unknowns as in the previous step). The
     * default: never.
     */
    virtual bool
    jacobian_reusable() const
    {
      return false;
    }

    /**
     * The norm the relative tolerance and the divergence test (growth by
     * 1e12) refer to, asked after each residual evaluation; @p initial_residual
     * is the norm of the first residual. The default is the initial residual;
     * the shell uses the magnitude of the forces of the last evaluation.
     */
    virtual double
    reference_norm(const double initial_residual) const
    {
      return initial_residual;
    }

    /**
     * A condition that must hold besides the small residual for the
     * iteration to count as converged (the shell: prescribed displacements
     * reached). The default has none.
     */
    virtual bool
    constraints_satisfied() const
    {
      return true;
    }

    /**
     * Solve J dx = -R for the update with the Jacobian and residual of the
     * last evaluations, to the relative @p tolerance (ignored by direct
     * solvers). @p first_iteration tells whether this is the first solve of
     * the Newton iteration (a preconditioner rebuilt 'every step').
     */
    virtual LinearSolve
    solve_for_update(const double tolerance, const bool first_iteration) = 0;

    /// Remember the current iterate x_k (the start of the line search).
    virtual void
    save_iterate() = 0;

    /// Set the iterate to x_k + @p alpha dx (and everything derived from it).
    virtual void
    set_iterate(const double alpha) = 0;
  };
} // namespace valvefsi

#endif
