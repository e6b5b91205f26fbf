#ifndef valvefsi_fluid_fluid_functionals_h
#define valvefsi_fluid_fluid_functionals_h

#include <deal.II/base/mpi_remote_point_evaluation.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <valvefsi/core/boundary_names.h>
#include <valvefsi/core/component.h>
#include <valvefsi/core/expression.h>
#include <valvefsi/core/point_list.h>
#include <valvefsi/fluid/fluid_solver.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * Subsection Fluid/Functionals: the quantities written to
   * functionals.csv each step. Column names (stable, documented in
   * doc/parameters.md):
   *   drag(<b>), lift(<b>), c_D(<b>), c_L(<b>)  force on the boundary group
   *                                         <b> (names joined by '+')
   *   p(<name>)         pressure at a point
   *   dp(<name>)        pressure difference between two points
   *   u(<name>), v(<name>)[, w(<name>)]  velocity at a point
   *   Q(<boundary>)     flow rate int u.n (outward normal)
   *   p_mean(<boundary>) mean pressure
   *   L2_u_error, H1_u_error, L2_p_error  errors against Exact solution
   */
  struct FluidFunctionalParameters
  {
    std::string  force_groups;
    std::string  drag_direction;
    std::string  lift_direction;
    double       reference_velocity = 0;
    double       reference_length   = 1;
    std::string  pressure_points;
    std::string  pressure_differences;
    std::string  velocity_points;
    std::string  flow_rate_boundaries;
    std::string  mean_pressure_boundaries;
    bool         exact_enabled = false;
    std::string  exact_velocity;
    std::string  exact_pressure;
    bool         exact_pressure_up_to_constant = true;
    unsigned int exact_interval                = 1;

    static void
    declare_parameters(dealii::ParameterHandler &prm, const unsigned int dim);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * Evaluates the fluid functionals of FluidFunctionalParameters on the
   * state at t_{n+1} of a FluidSolver.
   */
  template <int dim>
  class FluidFunctionals
  {
  public:
    FluidFunctionals(const FluidFunctionalParameters &params,
                     const FluidParameters           &fluid_params,
                     const BoundaryNames             &names,
                     const ExpressionConstants       &constants,
                     MPI_Comm                         comm);

    /// Precompute boundary DoF sets and cell filters (after solver setup).
    void
    setup(FluidSolver<dim> &solver);

    /// Values in column order for the state after @p step.
    FunctionalValues
    evaluate(FluidSolver<dim> &solver, const TimeStepInfo &step);

  private:
    struct ForceGroup
    {
      std::string                          name;
      std::set<dealii::types::boundary_id> ids;
      /// the group includes the fluid-wall interface ('interface')
      bool              interface = false;
      std::vector<bool> cell_filter;
      /// locally owned velocity DoFs on the group with their component
      std::vector<std::pair<dealii::types::global_dof_index, unsigned int>>
        dofs;
    };

    /// Force boundaries: groups separated by ';', names by ','.
    void
    parse_force_groups();

    /// Boundary names separated by ',' (checked against the known names).
    std::vector<std::string>
    parse_boundary_list(const std::string &list,
                        const std::string &entry) const;

    /// F_x.., drag, lift (and c_D, c_L) of every force group: the
    /// consistent reaction of the residual at t_{n+1}.
    void
    add_forces(FluidSolver<dim> &solver,
               const double      dt,
               FunctionalValues &values);

    /// p, dp, u, v(, w) at points (located again when the mesh moved).
    void
    add_point_values(FluidSolver<dim> &solver, FunctionalValues &values);

    /// Q (flow rates) and p_mean (mean pressures) of boundaries.
    void
    add_boundary_integrals(FluidSolver<dim> &solver,
                           FunctionalValues &values) const;

    /// L2/H1 errors against the exact solution (NaN between intervals).
    void
    add_exact_errors(FluidSolver<dim>   &solver,
                     const TimeStepInfo &step,
                     FunctionalValues   &values) const;

    const FluidFunctionalParameters &params;
    const FluidParameters           &fluid_params;
    const BoundaryNames             &names;
    MPI_Comm                         comm;

    std::vector<ForceGroup>                            forces;
    dealii::Tensor<1, dim>                             drag_dir, lift_dir;
    std::vector<NamedPoints<dim>>                      pressure_points;
    std::vector<NamedPoints<dim>>                      pressure_differences;
    std::vector<NamedPoints<dim>>                      velocity_points;
    std::vector<std::string>                           flow_boundaries;
    std::vector<std::string>                           mean_pressure_boundaries;
    std::vector<dealii::Point<dim>>                    all_points;
    dealii::Utilities::MPI::RemotePointEvaluation<dim> point_cache;
    bool                                               points_ready   = false;
    unsigned long                                      points_version = 0;
    std::unique_ptr<Expression<dim>>                   exact;
    dealii::TrilinosWrappers::MPI::Vector              reaction;
  };
} // namespace valvefsi

#endif
