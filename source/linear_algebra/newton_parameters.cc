#include <deal.II/base/exceptions.h>

#include <valvefsi/linear_algebra/newton_parameters.h>

#include <string>
#include <utility>
#include <vector>

namespace valvefsi
{
  namespace
  {
    /**
     * The enum value of the string @p value of the Selection entry
     * @p entry: one of @p choices (the pattern already checked it; a
     * choice missing here is a programming error reported as input error).
     */
    template <typename Enum>
    Enum
    translate(const std::string                               &entry,
              const std::string                               &value,
              const std::vector<std::pair<std::string, Enum>> &choices)
    {
      std::string known;
      for (const auto &choice : choices)
        {
          if (choice.first == value)
            return choice.second;
          known += (known.empty() ? "'" : ", '") + choice.first + "'";
        }
      AssertThrow(false,
                  dealii::ExcMessage("You specified '" + value + "' as " +
                                     entry + ", but only " + known +
                                     " are known."));
      return choices.front().second;
    }
  } // namespace



  void
  NewtonParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Nonlinear solver");
    prm.declare_entry("Maximum iterations",
                      "10",
                      Integer(1),
                      "Newton iterations per step (or for a steady solve).");
    prm.declare_entry("Absolute tolerance",
                      "1e-10",
                      Double(0),
                      "Converged when the l2 norm of the residual is below "
                      "this value ...");
    prm.declare_entry("Relative tolerance",
                      "1e-8",
                      Double(0),
                      "... or below this fraction of the residual of the "
                      "predictor (the first iterate).");
    prm.declare_entry("Line search",
                      "true",
                      Bool(),
                      "Backtracking line search on the residual norm "
                      "(step halved until the residual decreases).");
    prm.declare_entry("Maximum line search steps",
                      "6",
                      Integer(0),
                      "Maximum number of halvings.");
    prm.declare_entry(
      "Accept unconverged steps",
      "false",
      Bool(),
      "Continue the time loop when Newton reaches Maximum iterations "
      "without converging (as with a fixed number of iterations per step). "
      "Otherwise the run stops with status 'diverged'.");
    prm.declare_entry(
      "Jacobian update",
      "adaptive",
      Selection("every iteration|every step|adaptive|lagged"),
      "'every iteration': Newton's method; 'every step': assemble the "
      "Jacobian only in the first iteration of each step (modified Newton, "
      "later iterations assemble only the residual); 'adaptive': as 'every "
      "step', and again whenever an iteration reduced the residual by less "
      "than the Jacobian reuse factor; 'lagged': as 'adaptive', but a time "
      "step starts with the Jacobian of the last assembly if it belongs to "
      "the same equations (fluid: the same step size and unknowns), so a "
      "step may assemble none (a component that cannot tell behaves as "
      "'adaptive').");
    prm.declare_entry("Jacobian reuse factor",
                      "0.1",
                      Double(0, 1),
                      "Residual reduction per iteration below which "
                      "'adaptive' keeps the Jacobian.");
    prm.declare_entry(
      "Predictor",
      "constant rate",
      Selection("constant velocity|constant rate"),
      "Initial iterate of a time step: 'constant velocity' (u_{n+1} = u_n) or "
      "'constant rate' (u_{n+1} = u_n + dt du/dt_n, closer for smooth "
      "flows). Strongly imposed values are set in both cases.");
    prm.leave_subsection();
  }



  void
  NewtonParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Nonlinear solver");
    max_iterations     = prm.get_integer("Maximum iterations");
    absolute_tolerance = prm.get_double("Absolute tolerance");
    relative_tolerance = prm.get_double("Relative tolerance");
    line_search        = prm.get_bool("Line search");
    max_line_search    = prm.get_integer("Maximum line search steps");
    accept_unconverged = prm.get_bool("Accept unconverged steps");
    reuse_factor       = prm.get_double("Jacobian reuse factor");

    jacobian_update =
      translate<JacobianUpdate>("Jacobian update",
                                prm.get("Jacobian update"),
                                {{"every iteration",
                                  JacobianUpdate::every_iteration},
                                 {"every step", JacobianUpdate::every_step},
                                 {"adaptive", JacobianUpdate::adaptive},
                                 {"lagged", JacobianUpdate::lagged}});
    predictor =
      translate<Predictor>("Predictor",
                           prm.get("Predictor"),
                           {{"constant velocity", Predictor::constant_velocity},
                            {"constant rate", Predictor::constant_rate}});
    prm.leave_subsection();
  }
} // namespace valvefsi
