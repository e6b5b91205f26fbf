#ifndef valvefsi_linear_algebra_newton_parameters_h
#define valvefsi_linear_algebra_newton_parameters_h

#include <deal.II/base/parameter_handler.h>

namespace valvefsi
{
  /**
   * Newton iteration controls (subsection "Nonlinear solver" of a
   * component), the parameters of NewtonSolver. Converged when
   * ||R|| <= max(Absolute tolerance, Relative tolerance * ||R_0||) with R_0
   * the residual of the predictor. The choices of the .prm are enums here;
   * their strings are translated once, in parse_parameters().
   */
  struct NewtonParameters
  {
    /**
     * When to assemble the Jacobian: in every iteration (Newton's method),
     * in the first iteration of a step only (modified Newton), or in the
     * first iteration and whenever the last iteration reduced the residual
     * by less than the Jacobian reuse factor; 'lagged' as 'adaptive', but a
     * step starts with the last Jacobian when the problem can reuse it
     * (NewtonProblem::jacobian_reusable()).
     */
    enum class JacobianUpdate
    {
      every_iteration,
      every_step,
      adaptive,
      lagged
    };

    /// Initial iterate of a time step.
    enum class Predictor
    {
      constant_velocity, ///< u_{n+1} = u_n
      constant_rate      ///< u_{n+1} = u_n + dt du/dt_n
    };

    unsigned int   max_iterations     = 10;
    double         absolute_tolerance = 1e-10;
    double         relative_tolerance = 1e-8;
    bool           line_search        = true;
    unsigned int   max_line_search    = 6;
    bool           accept_unconverged = false;
    JacobianUpdate jacobian_update    = JacobianUpdate::adaptive;
    double         reuse_factor       = 0.1;
    Predictor      predictor          = Predictor::constant_rate;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };
} // namespace valvefsi

#endif
