#ifndef valvefsi_fluid_fluid_component_h
#define valvefsi_fluid_fluid_component_h

#include <deal.II/fe/mapping_q.h>
#include <deal.II/fe/mapping_q_cache.h>

#include <valvefsi/core/component.h>
#include <valvefsi/coupling/fluid_cell_terms.h>
#include <valvefsi/coupling/immersed_fluid.h>
#include <valvefsi/fluid/boundary_condition.h>
#include <valvefsi/fluid/fluid_functionals.h>
#include <valvefsi/fluid/fluid_parameters.h>
#include <valvefsi/fluid/fluid_solver.h>
#include <valvefsi/linear_algebra/linear_solver.h>
#include <valvefsi/postprocess/field_output.h>

#include <map>
#include <memory>

namespace valvefsi
{
  /**
   * The component "fluid": incompressible Navier-Stokes with ALE-VMS
   * stabilization on the scene's mesh. It owns the boundary conditions
   * (by boundary name), the discrete problem (FluidSolver), the functionals
   * and the field output.
   */
  template <int dim>
  class FluidComponent : public Component<dim>,
                         public WallKinematics<dim>,
                         public MovingMeshUser,
                         public ImmersedFluid<dim>
  {
  public:
    explicit FluidComponent(const SceneContext<dim> &context);

    static void
    declare_parameters(dealii::ParameterHandler &prm, const InputFile &input);

    std::string
    name() const override;

    void
    parse_parameters(dealii::ParameterHandler &prm) override;

    void
    connect(const std::vector<Component<dim> *> &components) override;

    void
    setup() override;

    void
    initialize(const double t0) override;

    SolveReport
    solve_steady() override;

    SolveReport
    predict(const TimeStepInfo &step) override;

    SolveReport
    solve_step(const TimeStepInfo &step) override;

    void
    accept_step(const TimeStepInfo &step) override;

    double
    time_error_estimate(const TimeStepInfo &step) const override;

    bool
    estimates_time_error() const override
    {
      return true;
    }

    void
    reject_step() override;

    FunctionalValues
    functionals(const TimeStepInfo &step) override;

    void
    write_output(const unsigned int output_index,
                 const double       time,
                 const std::string &suffix) override;

    std::map<std::string, unsigned long long>
    n_dofs() const override;

    std::string
    description() const override;

    std::map<std::string, double>
    phase_times() const override;

    std::map<std::string, unsigned long long>
    counters() const override;

    double
    coupling_residual(const TimeStepInfo &step) override;

    void
    follow_geometry(const TimeStepInfo &step) override;

    // WallKinematics (conforming FSI)
    const dealii::DoFHandler<dim> &
    wall_dof_handler() const override;

    unsigned int
    velocity_degree() const override;

    // MovingMeshUser: the mesh moves with the velocity's degree
    unsigned int
    geometry_degree() const override;

    double
    geometry_tolerance() const override;

    const dealii::TrilinosWrappers::MPI::Vector &
    wall_displacement() const override;

    const dealii::Mapping<dim> &
    wall_reference_mapping() const override;

    // ImmersedFluid (immersed coupling)
    const dealii::DoFHandler<dim> &
    immersed_dof_handler() const override;

    const dealii::Mapping<dim> &
    immersed_mapping() const override;

    const dealii::Mapping<dim> &
    immersed_reference_mapping() const override;

    unsigned long
    immersed_geometry_version() const override;

    const dealii::TrilinosWrappers::MPI::Vector &
    immersed_state(
      const typename ImmersedFluid<dim>::Level level) const override;

    dealii::Tensor<1, dim>
    immersed_force() const override;

  private:
    const SceneContext<dim>  &context;
    FluidParameters           params;
    LinearSolverParameters    linear_params;
    FluidFunctionalParameters functional_params;

    std::vector<std::unique_ptr<FluidBoundaryCondition<dim>>> conditions;
    std::map<dealii::types::boundary_id, FluidBoundaryCondition<dim> *> by_id;

    std::unique_ptr<dealii::MappingQCache<dim>> mapping; ///< fixed mesh
    const MeshKinematics<dim>                  *kinematics = nullptr;
    const ConformingWall<dim>                  *wall       = nullptr;
    /// extra cell terms found in connect() (the immersed coupling)
    std::vector<const FluidCellTerms<dim> *> cell_terms;
    FluidGeometry<dim>                       geometry;
    std::vector<std::string>                 condition_names;
    std::unique_ptr<FluidSolver<dim>>        solver;
    std::unique_ptr<FluidFunctionals<dim>>   functional_evaluator;
    std::unique_ptr<FieldOutput<dim>>        output;
  };
} // namespace valvefsi

#endif
