#ifndef valvefsi_wall_wall_component_h
#define valvefsi_wall_wall_component_h

#include <deal.II/base/mpi_remote_point_evaluation.h>

#include <valvefsi/core/component.h>
#include <valvefsi/core/point_list.h>
#include <valvefsi/coupling/conforming_wall.h>
#include <valvefsi/postprocess/field_output.h>
#include <valvefsi/wall/solid_material.h>
#include <valvefsi/wall/solid_solver.h>
#include <valvefsi/wall/wall_parameters.h>

#include <memory>
#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * The component "wall": a hyperelastic solid (the artery wall, or the
   * body of a solid benchmark). Without a fluid in the scene it is solved
   * alone by SolidSolver on all cells of the mesh. With a fluid, its cells
   * (Material ids) are part of the fluid's mesh and velocity field, and the
   * fluid solves both together (ConformingWall); the mesh motion then
   * follows the wall.
   *
   * Functionals: ux(<name>), uy(<name>)[, uz(<name>)] at the Displacement
   * points (reference coordinates) and, with Energy, strain_energy,
   * kinetic_energy and energy.
   */
  template <int dim>
  class WallComponent : public Component<dim>, public ConformingWall<dim>
  {
  public:
    explicit WallComponent(const SceneContext<dim> &context);

    static void
    declare_parameters(dealii::ParameterHandler &prm, const InputFile &input);

    std::string
    name() const override;

    void
    parse_parameters(dealii::ParameterHandler &prm) override;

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

    void
    connect(const std::vector<Component<dim> *> &components) override;

    // ConformingWall
    bool
    is_wall_cell(const dealii::types::material_id id) const override;

    const ConformingRegionKernel<dim> &
    region_kernel() const override;

    const WallBoundaryData<dim> &
    boundary_data() const override;

    void
    set_time(const double time) const override;

  private:
    /// The checks and objects of the mode chosen in connect(): the wall
    /// alone (its own SolidSolver) or conforming with the fluid.
    void
    configure_mode();

    const SceneContext<dim>            &context;
    WallParameters                      params;
    std::unique_ptr<SolidMaterial<dim>> material;
    WallBoundaryData<dim>               wall_boundaries;
    std::unique_ptr<SolidSolver<dim>>   solver;
    // conforming FSI
    bool                                               with_fluid = false;
    std::set<dealii::types::material_id>               wall_ids;
    std::unique_ptr<Expression<dim>>                   body_force;
    std::unique_ptr<SolidCellAssembler<dim>>           fsi_assembler;
    const WallKinematics<dim>                         *kinematics = nullptr;
    std::unique_ptr<FieldOutput<dim>>                  output;
    std::vector<NamedPoints<dim>>                      points; ///< one each
    std::unique_ptr<Expression<dim>>                   exact;
    dealii::Utilities::MPI::RemotePointEvaluation<dim> point_cache;
    bool                                               points_ready = false;
  };
} // namespace valvefsi

#endif
