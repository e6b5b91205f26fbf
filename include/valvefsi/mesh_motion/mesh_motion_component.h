#ifndef valvefsi_mesh_motion_mesh_motion_component_h
#define valvefsi_mesh_motion_mesh_motion_component_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/fe/mapping_q_cache.h>
#include <deal.II/lac/affine_constraints.h>

#include <valvefsi/core/boundary_displacement.h>
#include <valvefsi/core/component.h>
#include <valvefsi/coupling/conforming_wall.h>
#include <valvefsi/coupling/mesh_kinematics.h>
#include <valvefsi/mesh_motion/elastic_mesh_solver.h>
#include <valvefsi/postprocess/field_output.h>

#include <map>
#include <memory>

namespace valvefsi
{
  /**
   * Subsection "Mesh motion".
   */
  struct MeshMotionParameters
  {
    /// Method: a fictitious elastic problem, or a prescribed field d(x, t)
    enum class Method
    {
      elastic,
      prescribed
    };
    Method       method = Method::elastic;
    std::string  displacement;               ///< prescribed: d(x, t)
    unsigned int degree                 = 0; ///< 0: Fluid/Degree
    double       minimum_jacobian_ratio = 0.05;
    /// Mesh velocity level: the fluid residual's mesh velocity at t_{n+alpha_m}
    /// (true) or t_{n+alpha_f} (false)
    bool                  velocity_at_alpha_m = true;
    ElasticMeshParameters elastic;

    /// Boundary conditions/<name>, by name
    std::map<std::string, BoundaryDisplacementParameters> boundaries;

    /// The types (fixed | displacement | slide | free) and the
    /// documentation of the mesh motion's boundary conditions.
    static const BoundaryDisplacementParameters::Choices &
    boundary_choices();

    static void
    declare_parameters(dealii::ParameterHandler &prm,
                       const InputFile          &input,
                       const unsigned int        dim);

    void
    parse_parameters(dealii::ParameterHandler &prm, const BoundaryNames &names);
  };

  /**
   * The component "mesh motion": moves the scene's mesh, either by a
   * prescribed displacement field d(x, t) (for verification) or by the
   * fictitious linear-elastic problem of ElasticMeshSolver with displacement
   * data on named boundaries. The mesh velocity follows from d by the
   * generalized-alpha relation of the fluid, d_{n+1} = d_n + dt ((1 -
   * gamma) v_n + gamma v_{n+1}), so that geometry and mesh velocity are
   * integrated consistently in time.
   *
   * Each step the minimum ratio J/J_ref of the Jacobian determinants of the
   * deformed and undeformed cells (at the quadrature points and vertices)
   * is computed; below Minimum Jacobian ratio the run stops, before any
   * cell inverts, with the last good state written.
   */
  template <int dim>
  class MeshMotionComponent : public Component<dim>, public MeshKinematics<dim>
  {
  public:
    explicit MeshMotionComponent(const SceneContext<dim> &context);

    static void
    declare_parameters(dealii::ParameterHandler &prm, const InputFile &input);

    std::string
    name() const override;

    Block
    block() const override;

    void
    connect(const std::vector<Component<dim> *> &components) override;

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

    std::string
    step_summary() const override;

    std::map<std::string, unsigned long long>
    n_dofs() const override;

    std::string
    description() const override;

    std::map<std::string, double>
    phase_times() const override;

    std::map<std::string, unsigned long long>
    counters() const override;

    // MeshKinematics
    bool
    moves() const override;

    const dealii::DoFHandler<dim> &
    displacement_dof_handler() const override;

    const dealii::Mapping<dim> &
    mapping(const typename MeshKinematics<dim>::Level level) const override;

    const dealii::Mapping<dim> &
    reference_mapping() const override;

    const dealii::TrilinosWrappers::MPI::Vector &
    displacement(
      const typename MeshKinematics<dim>::Level level) const override;

    const dealii::TrilinosWrappers::MPI::Vector &
    velocity(const typename MeshKinematics<dim>::Level level) const override;

    unsigned long
    version() const override;

  private:
    /// d at time t into @p d (owned): prescribed field or elastic solve.
    unsigned int
    compute_displacement(const double                           t,
                         dealii::TrilinosWrappers::MPI::Vector &d);

    /// Update the ghosted vectors and mappings of both levels.
    void
    update_geometry(const TimeStepInfo *step);

    /// Fill @p cache with the configuration undeformed + @p d (ghosted).
    void
    initialize_mapping(dealii::MappingQCache<dim>                  &cache,
                       const dealii::TrilinosWrappers::MPI::Vector &d) const;

    /// Create and set up the elastic solver (collective).
    void
    setup_elastic();

    /// The moving boundary of the distance stiffening (collective; before
    /// the elastic solver's setup).
    void
    setup_boundary_distance();

    /// hanging nodes, wall cells and the homogeneous boundary data
    void
    make_homogeneous_constraints();

    /**
     * The constraints with the boundary data at time @p t. Built once:
     * when no hanging-node or slide line refers to a line with data, later
     * calls only replace the data's values (the constraint lines and their
     * entries do not change with time); otherwise rebuilt each call.
     */
    void
    make_constraints(const double t);

    /// Constrain the DoFs of the wall's cells to the wall's displacement
    /// (@p with_values) or to zero.
    void
    add_wall_constraints(dealii::AffineConstraints<double> &c,
                         const bool                         with_values) const;

    /// v_{n+1} from d_{n+1}, the geometry, and the inversion check.
    SolveReport
    finish_step(const TimeStepInfo &step, SolveReport report);

    /// Minimum J/J_ref over the mesh at the current level, and where.
    std::pair<double, dealii::Point<dim>>
    minimum_jacobian_ratio() const;

    const SceneContext<dim> &context;
    MeshMotionParameters     params;

    std::unique_ptr<dealii::FESystem<dim>> fe;
    dealii::DoFHandler<dim>                dofs;
    dealii::IndexSet                       owned, relevant;
    dealii::AffineConstraints<double>      hanging, homogeneous, constraints;
    /// The lines of constraints that carry the data (each once, with the
    /// wall entry or the boundary of each): the cache is updated through
    /// them when no other line refers to them (constraints_cached).
    std::vector<std::pair<dealii::types::global_dof_index, unsigned int>>
         wall_data_lines, boundary_data_lines;
    bool constraints_cached = false;

    std::unique_ptr<dealii::MappingQCache<dim>> reference;
    std::unique_ptr<dealii::MappingQCache<dim>> current_mapping;
    std::unique_ptr<dealii::MappingQCache<dim>> step_mapping;
    /// Incremental formulation: the mapping at d_old, where the elastic
    /// matrix of the step is assembled, and whether it is.
    std::unique_ptr<dealii::MappingQCache<dim>> base_mapping;
    bool                                        base_assembled = true;

    std::unique_ptr<Expression<dim>> prescribed;
    /// Boundary conditions (Method = elastic): displacement data of Type =
    /// fixed and displacement, the moving ones (displacement), slide
    BoundaryDisplacementData<dim>           boundary_data;
    BoundaryDistance<dim>                   moving_boundary;
    std::unique_ptr<ElasticMeshSolver<dim>> elastic;

    // a conforming wall drives the mesh: (mesh DoF, fluid DoF) of its cells
    const WallKinematics<dim> *wall_kinematics = nullptr;
    const ConformingWall<dim> *wall            = nullptr;
    std::vector<std::pair<dealii::types::global_dof_index,
                          dealii::types::global_dof_index>>
      wall_dofs;

    // owned (a: the mesh acceleration, following a conforming wall only)
    dealii::TrilinosWrappers::MPI::Vector d_old, d_new, v_old, v_new, a_old,
      a_new, work;
    // ghosted
    dealii::TrilinosWrappers::MPI::Vector d_current, v_current, d_step, v_step,
      d_base;

    unsigned long                     geometry_version  = 0;
    double                            current_min_ratio = 1;
    unsigned int                      last_iterations   = 0;
    unsigned long long                total_iterations  = 0;
    double                            solve_time        = 0;
    std::unique_ptr<FieldOutput<dim>> output;
  };
} // namespace valvefsi

#endif
