#ifndef valvefsi_fluid_fluid_solver_h
#define valvefsi_fluid_fluid_solver_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/core/component.h>
#include <valvefsi/core/generalized_alpha.h>
#include <valvefsi/coupling/conforming_wall.h>
#include <valvefsi/coupling/mesh_kinematics.h>
#include <valvefsi/fluid/boundary_condition.h>
#include <valvefsi/fluid/coarse_level.h>
#include <valvefsi/fluid/fluid_assembler.h>
#include <valvefsi/fluid/fluid_parameters.h>
#include <valvefsi/fluid/matrix_free_vms.h>
#include <valvefsi/linear_algebra/extrapolation_error.h>
#include <valvefsi/linear_algebra/linear_solver.h>

#include <map>
#include <memory>

namespace valvefsi
{
  /**
   * The configurations the fluid is assembled on. On a fixed mesh all three
   * mappings are the same object and kinematics is nullptr.
   */
  template <int dim>
  struct FluidGeometry
  {
    /// undeformed configuration (DoF support points at setup, normals of
    /// slip and tangential constraints)
    const dealii::Mapping<dim> *reference = nullptr;
    /// configuration at t_{n+1}: boundary values, functionals, output
    const dealii::Mapping<dim> *current = nullptr;
    /// configuration of the step's residual (t_{n+alpha_f})
    const dealii::Mapping<dim> *step = nullptr;
    /// the moving mesh (nullptr: fixed)
    const MeshKinematics<dim> *kinematics = nullptr;
  };

  /**
   * The discrete fluid problem: the Q_k-Q_k velocity-pressure space on the
   * scene's mesh, the constraints (hanging nodes, strong Dirichlet
   * velocities, pressure pin), the Jacobian and the state vectors, and the
   * Newton iteration of one step (or of the steady problem).
   *
   * Time levels (generalized-alpha, see GeneralizedAlpha): the unknowns of
   * a step are u_{n+1} and one pressure field P. P is the Lagrange
   * multiplier of div u_{n+alpha_f} = 0 and approximates p(t_{n+alpha_f})
   * to second order; the pressure at t_{n+1} is reconstructed as
   * p_{n+1} = (P - (1 - alpha_f) p_n) / alpha_f. state() holds u_{n+1} and
   * p_{n+1}; functionals and output use it.
   */
  /**
   * Throws an InputError about Mesh motion/Degree unless the mesh
   * displacement of @p kinematics has the fluid velocity's @p degree (the
   * mesh velocity lives in the velocity space).
   */
  template <int dim>
  void
  check_mesh_degree(const MeshKinematics<dim> &kinematics,
                    const unsigned int         degree);



  template <int dim>
  class FluidSolver
  {
  public:
    FluidSolver(const SceneContext<dim>                       &context,
                const FluidParameters                         &params,
                const LinearSolverParameters                  &linear_params,
                const FluidGeometry<dim>                      &geometry,
                const std::map<dealii::types::boundary_id,
                               FluidBoundaryCondition<dim> *> &bcs);

    /**
     * Conforming FSI (before setup()): the cells of @p wall are solved with
     * the fluid as one velocity field; the wall displacement is integrated
     * from it by the Newmark relation of generalized-alpha,
     *   d_{n+1} = d_n + dt u_n + dt^2 ((1/2 - beta) a_n + beta a_{n+1}),
     * beta = (1 + alpha_m - alpha_f)^2 / 4, a the velocity rate. Pressure
     * unknowns that no fluid cell touches are constrained to zero; the
     * fluid's boundary conditions apply to the boundaries that have fluid
     * faces, the wall's to the others.
     */
    void
    set_wall(const ConformingWall<dim> *wall);

    void
    setup();

    void
    initialize(const double t0);

    SolveReport
    solve_steady();

    void
    predict(const TimeStepInfo &step);

    SolveReport
    solve_step(const TimeStepInfo &step);

    void
    accept_step(const TimeStepInfo &step);

    /**
     * Adaptive time stepping: the relative local time-error estimate of
     * the velocity of the step just solved (ExtrapolationErrorEstimator);
     * negative when none is available (fixed steps, the first two steps).
     */
    double
    time_error_estimate(const TimeStepInfo &step) const;

    /// The time step in tau_M for a step of size @p dt (0: steady): @p dt,
    /// or Time/Time step with adaptive steps.
    double
    tau_time_step(const double dt) const;

    /// Return to the state of t_n (a later block of the step failed).
    void
    reject_step();

    /// u_{n+1} and p_{n+1} (ghosted).
    const dealii::TrilinosWrappers::MPI::Vector &
    state() const;

    /// u_n and p_n of the last accepted step (ghosted).
    const dealii::TrilinosWrappers::MPI::Vector &
    old_state() const;

    /// The configuration of the step's residual (t_{n+alpha_f}).
    const dealii::Mapping<dim> &
    step_mapping() const;

    /// Add an extra term of the cell residual (FluidAssembler::
    /// add_cell_terms(); call after setup()).
    void
    add_cell_terms(const FluidCellTerms<dim> *term);

    /// The total force of the extra cell terms at the fields of the last
    /// residual, summed over the ranks (FluidAssembler::cell_terms_force()).
    dealii::Tensor<1, dim>
    cell_terms_force() const;

    /// du/dt at t_{n+1} (ghosted; zero for steady problems).
    const dealii::TrilinosWrappers::MPI::Vector &
    rate() const;

    const dealii::DoFHandler<dim> &
    dof_handler() const;

    const dealii::Mapping<dim> &
    mapping() const;

    const FluidAssembler<dim> &
    assembler() const;

    /**
     * The residual of the state at t_{n+1} (state(), rate()) without
     * Dirichlet constraints and without the face terms of @p boundaries,
     * on the cells with cell_filter set: -(sum of its entries at the
     * velocity DoFs of the boundary) is the consistent force the fluid
     * exerts on the boundary (John 2004; for weak Dirichlet conditions the
     * conservative traction of Bazilevs & Hughes 2007).
     */
    void
    reaction_residual(const std::set<dealii::types::boundary_id> &boundaries,
                      const std::vector<bool>                    &cell_filter,
                      const double                                dt,
                      dealii::TrilinosWrappers::MPI::Vector      &result);

    /// Hanging-node constraints only (for consistent reaction forces).
    const dealii::AffineConstraints<double> &
    hanging_node_constraints() const;

    const dealii::IndexSet &
    locally_owned_dofs() const;

    const dealii::IndexSet &
    locally_relevant_dofs() const;

    unsigned long long
    n_dofs() const;

    /// Unknowns with zero lines (a conforming wall's pressure on no fluid
    /// cell, its fixed region), over all ranks.
    unsigned long long
    n_zero_dofs() const
    {
      return n_wall_zero_dofs;
    }

    /// Time of state().
    double
    time() const;

    /// Changes whenever the configuration changes (moving meshes).
    unsigned long
    geometry_version() const;

    /// Mesh velocity at t_{n+1} in the fluid's layout (ghosted), or
    /// nullptr on a fixed mesh.
    const dealii::TrilinosWrappers::MPI::Vector *
    mesh_velocity() const;

    /// The conforming wall (nullptr: none).
    const ConformingWall<dim> *
    conforming_wall() const
    {
      return wall;
    }

    /// d_{n+1} of a conforming wall in the velocity components (ghosted;
    /// zero without a wall).
    const dealii::TrilinosWrappers::MPI::Vector &
    wall_displacement() const;

    /**
     * Take up the geometry of the last coupling pass: move to the mesh's
     * current configuration (if it changed), re-impose the boundary values
     * there and update the state at t_{n+1} from the iterate.
     */
    void
    follow_geometry(const TimeStepInfo &step);

    /**
     * The l2 norm of the residual of the current iterate of step @p step on
     * the current configuration (after follow_geometry()): the measure of
     * the block-iterative coupling. Changes no state.
     */
    double
    coupling_residual(const TimeStepInfo &step);

    /// Wall times of the phases (assembly, preconditioner setup, solve).
    double assembly_time = 0;
    const LinearSolver &
    linear_solver() const;

    /// Jacobian assemblies so far.
    unsigned int
    n_jacobian_assemblies() const
    {
      return n_jacobians;
    }

  private:
    /// The steps of setup(): DoFs (Cuthill-McKee order) and hanging nodes;
    /// the conforming wall's unknowns and boundaries; the pressure pin;
    /// the constraints of the Newton updates; matrix and vectors; the map
    /// of the mesh velocities.
    void
    distribute_dofs();

    void
    classify_wall_dofs();

    dealii::types::global_dof_index
    find_pressure_pin() const;

    void
    make_zero_constraints();

    void
    setup_system();

    void
    setup_mesh_velocity();

    void
    make_constraints(const double time);

    /// Slip and zero tangential velocity on @p dof_handler's unknowns
    /// (the fluid's, or the p-multigrid coarse level's).
    void
    add_slip_constraints(dealii::AffineConstraints<double> &constraints,
                         const dealii::DoFHandler<dim>     &dof_handler) const;

    /// Hanging nodes, homogeneous strong velocities, slip: the Newton
    /// update's constraints without the wall's and the pin.
    void
    add_update_constraints(dealii::AffineConstraints<double> &constraints,
                           const dealii::DoFHandler<dim> &dof_handler) const;

    /// Linear solver/Preconditioner = p-multigrid (with the matrix-free
    /// operator): no Q_k matrix, the coarse level's instead.
    bool
    multigrid() const
    {
      return params.matrix_free && solver.two_level();
    }

    /// The fields and options of an assembly for @p step (nullptr:
    /// steady) at the current iterate.
    void
    assembly_inputs(const TimeStepInfo                    *step,
                    typename FluidAssembler<dim>::Fields  &fields,
                    typename FluidAssembler<dim>::Options &options);

    /// Wall boundary conditions and the pressure unknowns of the wall.
    void
    add_wall_constraints(dealii::AffineConstraints<double> &constraints) const;

    /// The mesh moved since the last call (block iteration): new mesh
    /// velocity and strongly imposed values.
    void
    follow_mesh(const TimeStepInfo &step);

    void
    set_pin(const TimeStepInfo *step);

    void
    compute_fields(const TimeStepInfo *step);

    double
    assemble_residual(const TimeStepInfo *step, const bool with_matrix);

    /// The Newton iteration (NewtonSolver) on the fluid problem of @p step
    /// (nullptr: steady) from the current iterate.
    SolveReport
    newton(const TimeStepInfo *step);

    /// The fluid problem as NewtonSolver sees it.
    class NewtonAdapter;

    void
    update_state(const TimeStepInfo *step);

    /// Copy the mesh velocities of the kinematics into the fluid layout
    /// (if they changed).
    void
    update_mesh_velocity();

    /// Add (uhat . grad) u0 to the initial rate (moving meshes).
    void
    add_mesh_convection_to_rate(const dealii::Function<dim> &initial_velocity);

    /// Flow rates of the flow-rate coupled conditions at the current
    /// fields; the low-rank Jacobian terms if @p with_derivative.
    void
    update_flow_rates(const TimeStepInfo *step, const bool with_derivative);

    const SceneContext<dim> &context;
    const FluidParameters   &params;
    const FluidGeometry<dim> geometry;
    std::map<dealii::types::boundary_id, FluidBoundaryCondition<dim> *> bcs;
    std::map<dealii::types::boundary_id, const FluidBoundaryCondition<dim> *>
      const_bcs;

    dealii::FESystem<dim>     fe;
    dealii::DoFHandler<dim>   dofs;
    dealii::IndexSet          owned;
    dealii::IndexSet          relevant;
    dealii::IndexSet          owned_pressure;
    std::vector<unsigned int> pressure_local; ///< positions in owned vectors
    dealii::types::global_dof_index pinned_dof;
    bool                            has_pin = false;

    dealii::AffineConstraints<double> hanging;
    dealii::AffineConstraints<double> zero_constraints;
    dealii::AffineConstraints<double> nonzero_constraints;

    std::unique_ptr<FluidAssembler<dim>> fluid_assembler;
    /// Preconditioner matrix = Q1 iso Q2: assembles the matrix the
    /// matrix-free Jacobian's preconditioner is built from
    std::unique_ptr<FluidAssembler<dim>> preconditioner_assembler;
    /// Preconditioner = p-multigrid: the Q1 level (its matrix outlives
    /// the AMG built from it, as the Jacobian below)
    std::unique_ptr<FluidCoarseLevel<dim>> coarse_level;
    // The matrix must outlive the preconditioners built from it (ML's
    // Ifpack smoothers keep pointers into it): declared first, destroyed
    // last.
    dealii::TrilinosWrappers::SparseMatrix jacobian;
    LinearSolver                           solver;

    /**
     * What the last assembled Jacobian is the derivative of, for 'lagged'
     * reuse: the chain-rule factors and the step size of tau_M it was
     * assembled with; invalid after setup_system() and in steady solves.
     */
    struct JacobianKey
    {
      bool   valid = false;
      double cf    = 0;
      double cm    = 0;
      double dt    = 0;
    };
    JacobianKey jacobian_key;

    /// The chain-rule factors and tau_M step size of a step's assembly.
    JacobianKey
    jacobian_key_of(const TimeStepInfo &step) const;

    unsigned int n_jacobians = 0; ///< Jacobian assemblies (for run.json)

    /// Jacobian operator = matrix-free: the cell terms' residual and
    /// operator (it applies the linearization of the last residual
    /// evaluation), and the residual the matrix assembly for the
    /// preconditioner writes (not the Newton's).
    std::unique_ptr<MatrixFreeVms<dim>>   matrix_free_vms;
    unsigned int                          matrix_free_q_1d = 0;
    dealii::TrilinosWrappers::MPI::Vector preconditioner_residual;
    bool                                  assemble_matrix =
      false; ///< matrix-free: this assembly is the matrix's

    /// Matrix-free: check that the scene's terms are all cell terms of
    /// fluid cells on a fixed mesh, and set the operator up.
    void
    setup_matrix_free();

    /// Preconditioner = p-multigrid: the Q1 level and the solver's levels.
    void
    setup_coarse_level();

    /// Matrix-free: assemble the Jacobian at the current iterate of
    /// @p step for the preconditioner (the Newton residual stays).
    const dealii::TrilinosWrappers::SparseMatrix &
    jacobian_for_preconditioner(const TimeStepInfo *step);

    // owned vectors
    dealii::TrilinosWrappers::MPI::Vector iterate;      ///< u_{n+1}, P
    dealii::TrilinosWrappers::MPI::Vector old_solution; ///< u_n, P_n
    dealii::TrilinosWrappers::MPI::Vector old_rate;     ///< udot_n
    dealii::TrilinosWrappers::MPI::Vector old_pressure; ///< p_n (pressure dofs)
    dealii::TrilinosWrappers::MPI::Vector new_rate;     ///< udot_{n+1}
    dealii::TrilinosWrappers::MPI::Vector residual;
    dealii::TrilinosWrappers::MPI::Vector update;
    dealii::TrilinosWrappers::MPI::Vector work;
    dealii::TrilinosWrappers::MPI::Vector previous;  ///< Newton line search
    dealii::TrilinosWrappers::MPI::Vector new_state; ///< u_{n+1}, p_{n+1}
    // ghosted vectors
    dealii::TrilinosWrappers::MPI::Vector state_ghosted; ///< for assembly
    dealii::TrilinosWrappers::MPI::Vector rate_ghosted;  ///< for assembly
    dealii::TrilinosWrappers::MPI::Vector output_state;  ///< u_{n+1}, p_{n+1}
    dealii::TrilinosWrappers::MPI::Vector output_rate;   ///< udot_{n+1}
    dealii::TrilinosWrappers::MPI::Vector output_old;    ///< u_n, p_n

    double current_time     = 0;
    double accepted_time    = 0; ///< of old_solution
    double constraints_time = -1e300;

    /// the accepted velocities (adaptive time stepping only)
    ExtrapolationErrorEstimator time_error;

    // moving mesh: mesh velocities in the fluid layout
    std::vector<std::pair<dealii::types::global_dof_index,
                          dealii::types::global_dof_index>>
                                          mesh_dof_map; ///< (fluid, mesh)
    unsigned long                         mesh_version = 0;
    dealii::TrilinosWrappers::MPI::Vector mesh_velocity_step; ///< ghosted
    dealii::TrilinosWrappers::MPI::Vector mesh_velocity_new;  ///< ghosted

    // flow-rate coupled conditions
    std::map<const FluidBoundaryCondition<dim> *,
             typename FluidAssembler<dim>::FlowRate>
                                           flow;
    std::vector<LinearSolver::LowRankTerm> low_rank;

    // conforming wall
    const ConformingWall<dim> *wall = nullptr;
    /// zero lines of the wall: pressure unknowns of no fluid cell and the
    /// velocity unknowns of Wall/Fixed region
    std::vector<dealii::types::global_dof_index> wall_zero_dofs;
    unsigned long long                           n_wall_zero_dofs = 0;
    std::vector<unsigned int> non_wall_local; ///< owned, on no wall cell
    dealii::TrilinosWrappers::MPI::Vector wall_d_old, wall_d_new;
    dealii::TrilinosWrappers::MPI::Vector wall_d_step, wall_d_current;
  };
} // namespace valvefsi

#endif
