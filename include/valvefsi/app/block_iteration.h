#ifndef valvefsi_app_block_iteration_h
#define valvefsi_app_block_iteration_h

#include <valvefsi/core/component.h>
#include <valvefsi/core/generalized_alpha.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * One time step n -> n+1 of a scene as an explicit list of actions (Hsu
   * et al. 2015, Sec. 2.5: block-iterative coupling with the full coupled
   * residuals):
   *
   *   predict:  mesh motion, flow, structure    (a mesh moved by data is
   *                                              at t_{n+1} first)
   *   pass k = 1, 2, ... (Scene/Coupling/Iterations):
   *     exchange to flow  the couplings hand the fluid the shells' points
   *     solve flow        fluid with a conforming wall (one velocity field)
   *     solve mesh motion the mesh follows the wall
   *     exchange to structure  the couplings hand the shells the fluid's
   *                       velocity (the immersed load)
   *     solve structure   the shells
   *     follow geometry   every component takes up the pass's geometry
   *     residuals         each component's coupled residual divided by its
   *                       own predictor residual; converged when the
   *                       largest is below Scene/Coupling/Tolerance
   *   finish passes:    the couplings update their multipliers
   *
   * With one pass there are no coupled residuals (the step is the blocks'
   * solves). Accepting or rejecting the step is the caller's action. A
   * new coupling (the immersed leaflets) adds its actions here as lines.
   */
  template <int dim>
  class BlockIteration
  {
  public:
    struct Settings
    {
      unsigned int max_passes = 1;
      /// relative tolerance of the coupled residual; 0: always max_passes
      double tolerance = 0;
      /// >= 2: one line per pass
      unsigned int verbosity = 1;
      bool         is_root   = true;
    };

    /// What happened in one step.
    struct Outcome
    {
      bool ok = true;
      /// the first report that was not accepted (when !ok)
      SolveReport  failed;
      unsigned int nonlinear_iterations = 0;
      unsigned int linear_iterations    = 0;
      unsigned int passes               = 0;
      /// final residual of the last block that made Newton iterations
      double last_residual = 0;
      /// the largest relative coupled residual of the last pass (0: none
      /// was evaluated)
      double coupled_residual = 0;
    };

    /// @p components in the scene's order (setup, output, functionals).
    BlockIteration(const std::vector<Component<dim> *> &components,
                   const Settings                      &settings);

    /// Run the actions of step @p step (the components are left at the
    /// step's last iterates; accept or reject them afterwards).
    Outcome
    advance(const TimeStepInfo &step);

  private:
    /// The predictors of one block (all of them, even after a failure).
    void
    predict(const Block block, const TimeStepInfo &step, Outcome &outcome);

    /// The solves of one block in pass @p pass; false when one failed.
    bool
    solve(const Block         block,
          const TimeStepInfo &step,
          const unsigned int  pass,
          Outcome            &outcome);

    void
    follow_geometry(const TimeStepInfo &step);

    /// Every component's exchange() towards block @p next.
    void
    exchange(const Block next, const TimeStepInfo &step);

    /// max over components of |R_c| / |R_c(predictor)|.
    double
    coupled_residual(const TimeStepInfo &step);

    std::vector<Component<dim> *> all;
    /// the components of each block, indexed by Block
    std::array<std::vector<Component<dim> *>, 4> blocks;
    Settings                                     settings;
    /// each component's initial residual of the current step
    std::map<const Component<dim> *, double> reference;
  };
} // namespace valvefsi

#endif
