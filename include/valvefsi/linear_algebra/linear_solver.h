#ifndef valvefsi_linear_algebra_linear_solver_h
#define valvefsi_linear_algebra_linear_solver_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/linear_algebra/block_preconditioner.h>
#include <valvefsi/linear_algebra/newton_problem.h>
#include <valvefsi/linear_algebra/two_level_preconditioner.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * Subsection "Linear solver" (of the fluid, of the wall): GMRES (right
   * preconditioned, so the tolerance is on the true residual) with a
   * preconditioner on the monolithic matrix, or a direct solver. The choices
   * are enums; the strings of the .prm are translated once, in
   * parse_parameters(), and 'auto' is resolved there too (resolve()).
   */
  struct LinearSolverParameters
  {
    enum class Solver
    {
      gmres,
      direct
    };
    enum class Preconditioner
    {
      automatic, ///< 'auto': resolved by resolve() before any solve
      ilu,
      amg,
      lu,
      block,      ///< BlockTriangularPreconditioner (velocity, pressure)
      p_multigrid ///< TwoLevelPreconditioner (the component's coarse level)
    };
    enum class Rebuild
    {
      always,
      every_step,
      adaptive
    };

    Solver         solver         = Solver::gmres;
    Preconditioner preconditioner = Preconditioner::ilu;
    /// the .prm said 'auto' (a component may refine the rule in connect())
    bool         automatic_preconditioner = false;
    double       relative_tolerance       = 1e-4;
    bool         adaptive_tolerance       = true;
    double       initial_tolerance        = 1e-2;
    double       absolute_tolerance       = 1e-13;
    unsigned int max_iterations           = 1000;
    unsigned int restart                  = 200;
    unsigned int ilu_fill                 = 1;
    unsigned int ilu_overlap              = 0;
    double       ilu_athresh              = 0;
    double       ilu_rthresh              = 1;
    unsigned int amg_smoother_sweeps      = 1;
    std::string  amg_smoother             = "ILU";
    double       amg_threshold            = 0.05;
    bool         amg_w_cycle              = false;
    /// ML smoother of levels 1, 2, ... (empty: amg_smoother on all levels)
    std::string  amg_coarse_smoother = "symmetric Gauss-Seidel";
    std::string  direct_solver       = "Amesos_Mumps";
    bool         block_velocity_ilu  = true;
    bool         compact_schur       = true;
    std::string  schur_smoother      = "symmetric Gauss-Seidel";
    unsigned int chebyshev_degree    = 3;
    unsigned int chebyshev_pre       = 0;
    bool         chebyshev_exact     = false;
    double       chebyshev_range     = 10;
    /// p-multigrid: coarse GMRES (0: one AMG cycle) and its tolerance
    unsigned int coarse_iterations  = 0;
    double       coarse_tolerance   = 1e-2;
    Rebuild      rebuild            = Rebuild::adaptive;
    unsigned int rebuild_iterations = 50;

    /// @p default_solver: the default of Solver (gmres or direct).
    static void
    declare_parameters(dealii::ParameterHandler &prm,
                       const std::string        &default_solver = "gmres");

    /**
     * Reads the subsection and resolves 'auto' (see resolve()); @p steady
     * tells whether the problem solved is steady.
     */
    void
    parse_parameters(dealii::ParameterHandler &prm, const bool steady);

    /**
     * The documented meaning of Preconditioner = auto, the same for every
     * component: 'ilu' for steady problems (monolithic AMG does not converge
     * for steady saddle-point systems) and 'amg' for transient ones.
     */
    static Preconditioner
    resolve(const Preconditioner choice, const bool steady);

    /// The .prm spelling of a preconditioner (for logs and run.json).
    static std::string
    name(const Preconditioner choice);
  };

  /**
   * Solves J x = b for the fluid Jacobian. Keeps the preconditioner between
   * calls and rebuilds it according to Rebuild preconditioner: 'always',
   * 'every step' (first Newton iteration of a step) or 'adaptive' (when the
   * previous solve needed more than Rebuild iterations or failed).
   */
  class LinearSolver
  {
  public:
    struct Result
    {
      unsigned int iterations = 0;
      bool         converged  = false;
      bool         rebuilt    = false;
      /// the ILU's diagonal shift in effect, if this solve raised it
      double raised_shift = 0;

      /// The outcome as a NewtonProblem reports it from solve_for_update()
      /// (a rebuilt preconditioner noted for the verbose output).
      NewtonProblem::LinearSolve
      newton_outcome() const;
    };

    /// A term c v v^T added to the matrix (flow-rate coupled outflows).
    struct LowRankTerm
    {
      double                                       coefficient = 0;
      const dealii::TrilinosWrappers::MPI::Vector *vector      = nullptr;
    };

    explicit LinearSolver(const LinearSolverParameters &params);

    /// Constant modes per component (for AMG), from DoFTools.
    void
    set_constant_modes(const std::vector<std::vector<bool>> &modes,
                       const bool                            higher_order);

    /**
     * The two blocks of 'block' (before the first solve): @p owned, the
     * locally owned unknowns, and @p second those of block 1 (the
     * pressure). A solver without them refuses 'block'.
     */
    void
    set_blocks(const dealii::IndexSet &owned,
               const dealii::IndexSet &second,
               const MPI_Comm          comm);

    /**
     * The levels of 'p-multigrid' (before the first solve): the transfer
     * and diagonal of the component's fine operator and the constant modes
     * of the coarse unknowns (for its AMG). With them, the matrix that
     * solve() is given for the preconditioner is the coarse level's. A
     * solver without them refuses 'p-multigrid'.
     */
    void
    set_two_level(const TwoLevelPreconditioner::Levels &levels,
                  const std::vector<std::vector<bool>> &coarse_modes);

    /// Whether the preconditioner is the two-level one of set_two_level().
    bool
    two_level() const
    {
      return params.preconditioner ==
             LinearSolverParameters::Preconditioner::p_multigrid;
    }

    /// Forget the preconditioner (e.g. after the matrix pattern changed).
    void
    invalidate();

    /// The parameters it was made with (e.g. for the ForcingTerm of the
    /// Newton iteration that calls it).
    const LinearSolverParameters &
    parameters() const
    {
      return params;
    }

    /**
     * Solve with relative tolerance @p tolerance on ||b|| (see
     * ForcingTerm). @p new_step tells whether this is the first solve of
     * a time step.
     */
    /**
     * With @p low_rank terms, the operator is matrix + sum c v v^T (applied
     * matrix-free) and the preconditioner P is corrected by the Woodbury
     * formula, (P + V C V^T)^{-1} = P^{-1} - Z (C^{-1} + V^T Z)^{-1} Z^T...
     * with Z = P^{-1} V, so the low-rank part costs GMRES nothing; with the
     * direct solver the same formula gives the exact solution.
     */
    Result
    solve(const dealii::TrilinosWrappers::SparseMatrix &matrix,
          dealii::TrilinosWrappers::MPI::Vector        &x,
          const dealii::TrilinosWrappers::MPI::Vector  &b,
          const bool                                    new_step,
          const double                                  tolerance,
          const std::vector<LowRankTerm>               &low_rank = {});

    /// dst = A src.
    using Operator =
      std::function<void(dealii::TrilinosWrappers::MPI::Vector &,
                         const dealii::TrilinosWrappers::MPI::Vector &)>;

    /**
     * As solve(), with the operator @p op instead of the matrix (GMRES
     * only): the preconditioner is built from the matrix that
     * @p matrix_for_preconditioner returns, which is called only when a
     * (re)build is due, e.g. to assemble the Jacobian at the current
     * iterate.
     */
    Result
    solve(const Operator &op,
          const std::function<const dealii::TrilinosWrappers::SparseMatrix &()>
                                                &matrix_for_preconditioner,
          dealii::TrilinosWrappers::MPI::Vector &x,
          const dealii::TrilinosWrappers::MPI::Vector &b,
          const bool                                   new_step,
          const double                                 tolerance,
          const std::vector<LowRankTerm>              &low_rank = {});

    /// Wall time spent in building preconditioners and in iterating.
    double       setup_time = 0;
    double       solve_time = 0;
    unsigned int n_setups   = 0; ///< preconditioner (or factorization) builds
    /// p-multigrid with a coarse GMRES: its iterations over all solves
    unsigned long long coarse_iterations = 0;
    /// times a fresh ILU failed and was rebuilt with a larger shift
    unsigned int n_shift_increases = 0;

    /**
     * The relative threshold (diagonal factor) of the ILU in use: ILU
     * relative threshold, raised when a fresh factorization failed.
     */
    double
    ilu_shift() const
    {
      return std::max(shift, params.ilu_rthresh);
    }

  private:
    void
    build(const dealii::TrilinosWrappers::SparseMatrix &matrix);

    Result
    iterate(const Operator                              &op,
            dealii::TrilinosWrappers::MPI::Vector       &x,
            const dealii::TrilinosWrappers::MPI::Vector &b,
            const unsigned int                           max_iterations,
            const std::vector<LowRankTerm>              &low_rank);

    /// Whether the preconditioner contains an ILU factorization (which a
    /// diagonal shift can make stable).
    bool
    uses_ilu() const;

    /// The rebuild rule and the retry with a new preconditioner, for
    /// both forms of solve().
    Result
    solve_iteratively(
      const Operator &op,
      const std::function<const dealii::TrilinosWrappers::SparseMatrix &()>
                                                  &matrix_for_preconditioner,
      dealii::TrilinosWrappers::MPI::Vector       &x,
      const dealii::TrilinosWrappers::MPI::Vector &b,
      const bool                                   new_step,
      const std::vector<LowRankTerm>              &low_rank);

    const LinearSolverParameters  &params;
    std::vector<std::vector<bool>> constant_modes;
    bool                           higher_order = false;

    std::unique_ptr<dealii::TrilinosWrappers::PreconditionBase> preconditioner;
    /// 'block': kept over rebuilds (its copy plan outlives a matrix)
    std::unique_ptr<BlockTriangularPreconditioner>    block;
    const dealii::TrilinosWrappers::PreconditionBase *active = nullptr;
    dealii::IndexSet                                  block_owned, block_second;
    MPI_Comm block_comm = MPI_COMM_NULL;
    std::unique_ptr<dealii::TrilinosWrappers::SolverDirect> direct;
    /// 'p-multigrid': the levels, the coarse modes, the preconditioner
    /// (whose coarse AMG is 'preconditioner') and the current operator
    TwoLevelPreconditioner::Levels          levels;
    bool                                    has_levels = false;
    std::vector<std::vector<bool>>          coarse_modes;
    std::unique_ptr<TwoLevelPreconditioner> multigrid;
    const Operator                         *current_operator = nullptr;
    bool                                    valid            = false;
    unsigned int                            last_iterations  = 0;
    bool                                    last_failed      = false;
    /// the raised ILU shift (0: ILU relative threshold as given)
    double shift              = 0;
    double relative_tolerance = 1e-4; ///< of the current solve
  };
} // namespace valvefsi

#endif
