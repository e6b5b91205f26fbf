#ifndef valvefsi_wall_solid_solver_h
#define valvefsi_wall_solid_solver_h

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/core/component.h>
#include <valvefsi/core/expression.h>
#include <valvefsi/coupling/wall_boundary_data.h>
#include <valvefsi/linear_algebra/linear_solver.h>
#include <valvefsi/wall/solid_cell_assembler.h>
#include <valvefsi/wall/wall_parameters.h>

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <vector>

namespace valvefsi
{
  /**
   * The wall alone (no fluid): total-Lagrangian elastodynamics with the
   * displacement d_{n+1} as unknown, on all cells of the scene's mesh.
   *
   * Time integration: generalized-alpha for second-order systems in the
   * form of Bazilevs et al. (Comput. Mech. 43, 2008) with the fluid's
   * alpha_m, alpha_f, gamma (GeneralizedAlpha) and beta = (1 + alpha_m -
   * alpha_f)^2 / 4:
   *   d_{n+1} = d_n + dt v_n + dt^2 ((1/2 - beta) a_n + beta a_{n+1}),
   *   v_{n+1} = v_n + dt ((1 - gamma) a_n + gamma a_{n+1}),
   * residual with d, v at t_{n+alpha_f} and a at t_{n+alpha_m}. rho_inf = 1
   * gives the trapezoidal rule (no numerical dissipation).
   * The initial acceleration solves the equation of motion at t_0.
   */
  template <int dim>
  class SolidSolver
  {
  public:
    SolidSolver(const SceneContext<dim>     &context,
                const WallParameters        &params,
                const SolidMaterial<dim>    &material,
                const WallBoundaryData<dim> &boundaries);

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
    accept_step();

    void
    reject_step();

    /// d_{n+1}, v_{n+1} (ghosted)
    const dealii::TrilinosWrappers::MPI::Vector &
    displacement() const;

    const dealii::TrilinosWrappers::MPI::Vector &
    velocity() const;

    const dealii::DoFHandler<dim> &
    dof_handler() const;

    const dealii::Mapping<dim> &
    mapping() const;

    /// (stored energy, kinetic energy) of the state at t_{n+1}
    std::pair<double, double>
    energies() const;

    unsigned long long
    n_dofs() const;

    double assembly_time = 0;
    double solve_time    = 0;

  private:
    struct Evaluation
    {
      const dealii::TrilinosWrappers::MPI::Vector *d = nullptr;
      const dealii::TrilinosWrappers::MPI::Vector *v = nullptr;
      const dealii::TrilinosWrappers::MPI::Vector *a = nullptr;
      typename SolidCellAssembler<dim>::Factors    factors;
      double                                       time = 0;
    };

    void
    make_constraints(const double time, const double scale = 1.0);

    /// Residual (zero at constrained DoFs) and optionally the matrix;
    /// returns the l2 norm of the residual.
    /// The residual vector holds -R (the Newton right-hand side); with
    /// @p lifting, those constraints (boundary-value increments) instead
    /// of the homogeneous ones.
    double
    assemble(const Evaluation                        &evaluation,
             const bool                               with_matrix,
             const dealii::AffineConstraints<double> *lifting = nullptr);

    /// From the iterate: v_{n+1}, a_{n+1} and the step-level fields.
    void
    compute_fields(const TimeStepInfo *step);

    Evaluation
    evaluation(const TimeStepInfo *step) const;

    /// With @p lifted, the first iteration applies the increment of the
    /// boundary values through the Newton update (steady load steps).
    SolveReport
    newton(const TimeStepInfo *step, const bool lifted);

    /// The wall problem as NewtonSolver sees it.
    class NewtonAdapter;

    const SceneContext<dim>          &context;
    const WallParameters             &params;
    const WallBoundaryData<dim>      &boundaries;
    const unsigned int                degree;
    double                            load_factor = 1.0; ///< load stepping
    std::unique_ptr<Expression<dim>>  body_force;
    SolidCellAssembler<dim>           cell_assembler;
    dealii::FE_Q<dim>                 fe_scalar;
    dealii::FESystem<dim>             fe;
    dealii::MappingQ<dim>             reference_mapping;
    dealii::QGauss<dim>               quadrature;
    dealii::QGauss<dim - 1>           face_quadrature;
    dealii::DoFHandler<dim>           dofs;
    dealii::IndexSet                  owned, relevant;
    dealii::AffineConstraints<double> zero_constraints, nonzero_constraints;
    /// DoFs of Fixed region (found once in setup())
    std::vector<dealii::types::global_dof_index> fixed_dofs;

    dealii::TrilinosWrappers::SparseMatrix matrix;
    LinearSolver                           solver;

    // owned
    dealii::TrilinosWrappers::MPI::Vector x; ///< d_{n+1} iterate
    dealii::TrilinosWrappers::MPI::Vector d_old, v_old, a_old, v_new, a_new;
    dealii::TrilinosWrappers::MPI::Vector residual, update, previous, work;
    // ghosted
    dealii::TrilinosWrappers::MPI::Vector d_step, v_step, a_step;
    dealii::TrilinosWrappers::MPI::Vector d_current, v_current;
  };
} // namespace valvefsi

#endif
