#ifndef valvefsi_linear_algebra_forcing_term_h
#define valvefsi_linear_algebra_forcing_term_h

namespace valvefsi
{
  struct LinearSolverParameters;

  /**
   * The relative tolerance of the linear solve in each Newton iteration of
   * an inexact Newton method (Eisenstat & Walker, SIAM J. Sci. Comput. 17,
   * 1996). An iterative solve to a fixed tight tolerance wastes work far
   * from the root, where Newton's linear model is poor anyway; a loose one
   * near the root destroys quadratic convergence. Choice 2 of Eisenstat and
   * Walker ties the tolerance to the observed reduction of the residual,
   *   eta_k = gamma (|R_k| / |R_{k-1}|)^alpha,  gamma = 0.9, alpha = 2,
   * with their safeguard (eta_k >= gamma eta_{k-1}^alpha when that is above
   * 0.1), clipped to [minimum, 0.1], and never tighter than needed to bring
   * the residual to half the Newton tolerance (no oversolving).
   *
   * One object serves one Newton iteration sequence: the safeguard uses the
   * tolerance of the previous iteration.
   */
  class ForcingTerm
  {
  public:
    /// Exact linear solves (direct solvers): the tolerance is always 0.
    ForcingTerm() = default;

    /**
     * @p minimum is the tolerance of every iteration if not @p adaptive;
     * with @p adaptive, the first iteration uses @p initial and later ones
     * the Eisenstat-Walker value.
     */
    ForcingTerm(const double minimum,
                const bool   adaptive,
                const double initial);

    /// From Relative tolerance, Adaptive tolerance and Initial tolerance of
    /// a component's "Linear solver" subsection.
    explicit ForcingTerm(const LinearSolverParameters &linear);

    /**
     * The relative tolerance for Newton iteration @p iteration (0-based)
     * with residual norms @p residual (current) and @p previous_residual,
     * and the Newton tolerance @p newton_tolerance on the residual norm.
     */
    double
    value(const unsigned int iteration,
          const double       residual,
          const double       previous_residual,
          const double       newton_tolerance);

  private:
    double minimum  = 0;
    bool   adaptive = false;
    double initial  = 0;
    double last     = 0; ///< the value of the previous iteration
  };
} // namespace valvefsi

#endif
