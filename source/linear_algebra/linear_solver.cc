#include <deal.II/base/timer.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/vector.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/linear_algebra/linear_solver.h>
#include <valvefsi/linear_algebra/trilinos_setup.h>

#include <map>
#include <sstream>

namespace valvefsi
{
  namespace
  {
    /// The entries of the p-multigrid: its Chebyshev smoother and its
    /// coarse correction.
    void
    declare_p_multigrid_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.declare_entry("Chebyshev degree",
                        "3",
                        Integer(1, 20),
                        "'p-multigrid': degree of the Chebyshev smoother after "
                        "the coarse correction (degree products with the "
                        "operator per application).");
      prm.declare_entry(
        "Chebyshev pre-smoothing degree",
        "0",
        Integer(0, 20),
        "'p-multigrid': degree of the Chebyshev smoother before "
        "the coarse correction (degree products with the "
        "operator per application; 0: none, the cycle starts "
        "with the coarse correction).");
      prm.declare_entry(
        "Chebyshev second derivatives",
        "false",
        Bool(),
        "'p-multigrid': the smoother's products include the "
        "second derivatives of the Jacobian's variation (the "
        "viscous term of the strong residual in the "
        "stabilization). Without them a product costs about a "
        "fifth less; the iterations are the same within 1 % "
        "on the Womersley flow (doc/benchmarks/p-multigrid.md).");
      prm.declare_entry(
        "Coarse GMRES iterations",
        "0",
        Integer(0, 1000),
        "'p-multigrid': 0: the coarse correction is one cycle of the "
        "coarse level's AMG (Q1 matrix); n > 0: at most n GMRES "
        "iterations on the Q1 matrix preconditioned by that AMG, to "
        "Coarse GMRES tolerance, and the outer solver is flexible GMRES. "
        "On the Womersley flow 10 iterations take the outer iterations "
        "from 19.1 to 11.5 per Newton step at 89k DoFs (3 to 10 % more "
        "time) and from 31.0 to 14.2 at 2M DoFs (9 % less time; "
        "doc/benchmarks/p-multigrid.md, large.md).");
      prm.declare_entry("Coarse GMRES tolerance",
                        "1e-2",
                        Double(1e-12, 1),
                        "'p-multigrid': residual reduction of the coarse "
                        "GMRES (with Coarse GMRES iterations > 0).");
      prm.declare_entry("Chebyshev smoothing range",
                        "10",
                        Double(1.01),
                        "'p-multigrid': the smoother damps the eigenvalues of "
                        "diag(A)^{-1} A between lambda_max / range and 1.2 "
                        "lambda_max (lambda_max from 15 power iterations when "
                        "the preconditioner is built).");
    }
  } // namespace

  void
  LinearSolverParameters::declare_parameters(dealii::ParameterHandler &prm,
                                             const std::string &default_solver)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Linear solver");
    prm.declare_entry("Solver",
                      default_solver,
                      Selection("gmres|direct"),
                      "'gmres': restarted GMRES with right preconditioning; "
                      "'direct': sparse LU of every Jacobian (Direct solver).");
    prm.declare_entry(
      "Preconditioner",
      "auto",
      Selection("auto|ilu|amg|lu|block|p-multigrid"),
      "Preconditioner of GMRES on the component's monolithic matrix: 'auto' "
      "is 'amg' for transient and 'ilu' for steady problems, the same rule "
      "for every component (the fluid's monolithic AMG does not converge for "
      "steady saddle-point systems), except 'ilu' for a fluid with an "
      "immersed shell (nor for the reduced tau_M near the shell), 'ilu' "
      "(Ifpack ILU(k), additive Schwarz over ranks), 'amg' (ML algebraic "
      "multigrid with the constant modes of all components), 'lu' (sparse LU "
      "of the matrix it was built from, reused while it pays), 'block' "
      "(fluid: block upper-triangular, one AMG cycle on the velocity block "
      "and one on the SIMPLE Schur complement of the pressure, see "
      "Block velocity preconditioner and Schur complement), 'p-multigrid' "
      "(fluid with Jacobian operator = matrix-free: two levels, Chebyshev "
      "smoothing with the matrix-free Q_k Jacobian and its diagonal, and one "
      "AMG cycle, with the AMG entries, of the Q1 Jacobian on the same cells "
      "for the coarse correction; no Q_k matrix is stored, see Chebyshev "
      "degree).");
    prm.declare_entry("Relative tolerance",
                      "1e-4",
                      Double(0, 1),
                      "GMRES stops when ||b - J x|| <= this * ||b|| (b is the "
                      "Newton residual); with Adaptive tolerance this is the "
                      "smallest tolerance used.");
    prm.declare_entry(
      "Adaptive tolerance",
      "true",
      Bool(),
      "Inexact Newton: choose the GMRES tolerance of each Newton iteration "
      "by the Eisenstat-Walker rule (choice 2), loose far from the solution "
      "and tight near it, never tighter than needed for the Newton "
      "tolerance.");
    prm.declare_entry("Initial tolerance",
                      "1e-2",
                      Double(0, 1),
                      "GMRES tolerance of the first Newton iteration of a step "
                      "with Adaptive tolerance.");
    prm.declare_entry("Absolute tolerance",
                      "1e-13",
                      Double(0),
                      "... or below this absolute value.");
    prm.declare_entry("Maximum iterations", "1000", Integer(1), "GMRES limit.");
    prm.declare_entry("Restart", "200", Integer(5), "GMRES restart length.");
    prm.declare_entry("ILU fill", "1", Integer(0), "Fill level k of ILU(k).");
    prm.declare_entry("ILU overlap",
                      "0",
                      Integer(0),
                      "Overlap of the additive Schwarz blocks across ranks.");
    prm.declare_entry("ILU absolute threshold",
                      "0",
                      Double(0),
                      "Value added to the diagonal before factorization.");
    prm.declare_entry(
      "ILU relative threshold",
      "1",
      Double(1),
      "Factor applied to the diagonal before factorization "
      "(a value slightly above 1, e.g. 1.02, keeps the "
      "pivots of an indefinite system away from zero). When "
      "a freshly built ILU fails (GMRES stagnates at "
      "Maximum iterations or meets a NaN), it is rebuilt "
      "with the excess of the factor over 1 doubled (a factor "
      "of 1 becomes 1.02; 1.02 becomes 1.04, then 1.08; at "
      "most three times), and the raised factor stays for "
      "the rest of the run (the fluid counts these in run.json: "
      "fluid ILU shift increases).");
    prm.declare_entry("AMG smoother",
                      "ILU",
                      Selection("ILU|Gauss-Seidel|symmetric Gauss-Seidel|"
                                "Jacobi|Chebyshev"),
                      "ML smoother type.");
    prm.declare_entry("AMG smoother sweeps",
                      "1",
                      Integer(1),
                      "Smoother sweeps per level.");
    prm.declare_entry("AMG aggregation threshold",
                      "0.05",
                      Double(0),
                      "ML aggregation threshold.");
    prm.declare_entry("AMG W-cycle", "false", Bool(), "W- instead of V-cycle.");
    prm.declare_entry(
      "AMG coarse-level smoother",
      "symmetric Gauss-Seidel",
      Selection("same|ILU|Gauss-Seidel|symmetric Gauss-Seidel|Jacobi|"
                "Chebyshev"),
      "ML smoother of the levels below the finest (above the coarsest, which "
      "is solved directly); 'same': AMG smoother on every level. Smoothed "
      "aggregation makes those levels dense (Q2 3D: about 1,300 entries per "
      "row on level 1), where an ILU costs as much as the rest of the setup "
      "(doc/benchmarks/scaling.md).");
    prm.declare_entry("Direct solver",
                      "Amesos_Mumps",
                      Selection("Amesos_Mumps|Amesos_Klu"),
                      "Amesos package for 'direct' and 'lu'.");
    prm.declare_entry("Block velocity preconditioner",
                      "ilu",
                      Selection("amg|ilu"),
                      "'block': the velocity block's preconditioner, ILU (with "
                      "the ILU entries) or ML AMG (with the AMG entries). ILU "
                      "by measurement: the grad-div stabilization couples the "
                      "velocity components, and one AMG cycle needs 2-10x the "
                      "GMRES iterations (doc/benchmarks/solvers.md).");
    prm.declare_entry(
      "Schur complement",
      "compact SIMPLE",
      Selection("compact SIMPLE|SIMPLE"),
      "'block': approximation of the pressure Schur complement, "
      "S = D - C diag(A)^{-1} B (D the pressure stabilization block); "
      "'compact SIMPLE' keeps it on the pattern of D and adds the rest of "
      "each row to the diagonal (for Q2 in 3D a sixth of the entries of "
      "'SIMPLE').");
    prm.declare_entry("Schur smoother",
                      "symmetric Gauss-Seidel",
                      Selection("ILU|Gauss-Seidel|symmetric Gauss-Seidel|"
                                "Jacobi|Chebyshev"),
                      "'block': ML smoother of the Schur complement's AMG.");
    declare_p_multigrid_parameters(prm);
    prm.declare_entry(
      "Rebuild preconditioner",
      "adaptive",
      Selection("always|every step|adaptive"),
      "'always': at every Newton iteration; 'every step': at the first "
      "iteration of each time step; 'adaptive': only when the previous "
      "solve took more than Rebuild iterations or failed.");
    prm.declare_entry("Rebuild iterations",
                      "50",
                      Integer(1),
                      "Threshold of 'adaptive'.");
    prm.leave_subsection();
  }



  void
  LinearSolverParameters::parse_parameters(dealii::ParameterHandler &prm,
                                           const bool                steady)
  {
    static const std::map<std::string, Preconditioner> preconditioners = {
      {"auto", Preconditioner::automatic},
      {"ilu", Preconditioner::ilu},
      {"amg", Preconditioner::amg},
      {"lu", Preconditioner::lu},
      {"block", Preconditioner::block},
      {"p-multigrid", Preconditioner::p_multigrid}};
    static const std::map<std::string, Rebuild> rebuilds = {
      {"always", Rebuild::always},
      {"every step", Rebuild::every_step},
      {"adaptive", Rebuild::adaptive}};
    prm.enter_subsection("Linear solver");
    solver = prm.get("Solver") == "direct" ? Solver::direct : Solver::gmres;
    automatic_preconditioner = prm.get("Preconditioner") == "auto";
    preconditioner =
      resolve(preconditioners.at(prm.get("Preconditioner")), steady);
    relative_tolerance  = prm.get_double("Relative tolerance");
    adaptive_tolerance  = prm.get_bool("Adaptive tolerance");
    initial_tolerance   = prm.get_double("Initial tolerance");
    absolute_tolerance  = prm.get_double("Absolute tolerance");
    max_iterations      = prm.get_integer("Maximum iterations");
    restart             = prm.get_integer("Restart");
    ilu_fill            = prm.get_integer("ILU fill");
    ilu_overlap         = prm.get_integer("ILU overlap");
    ilu_athresh         = prm.get_double("ILU absolute threshold");
    ilu_rthresh         = prm.get_double("ILU relative threshold");
    amg_smoother        = prm.get("AMG smoother");
    amg_smoother_sweeps = prm.get_integer("AMG smoother sweeps");
    amg_threshold       = prm.get_double("AMG aggregation threshold");
    amg_w_cycle         = prm.get_bool("AMG W-cycle");
    amg_coarse_smoother = prm.get("AMG coarse-level smoother");
    if (amg_coarse_smoother == "same")
      amg_coarse_smoother.clear();
    direct_solver      = prm.get("Direct solver");
    block_velocity_ilu = prm.get("Block velocity preconditioner") == "ilu";
    compact_schur      = prm.get("Schur complement") == "compact SIMPLE";
    schur_smoother     = prm.get("Schur smoother");
    chebyshev_degree   = prm.get_integer("Chebyshev degree");
    chebyshev_pre      = prm.get_integer("Chebyshev pre-smoothing degree");
    chebyshev_exact    = prm.get_bool("Chebyshev second derivatives");
    coarse_iterations  = prm.get_integer("Coarse GMRES iterations");
    coarse_tolerance   = prm.get_double("Coarse GMRES tolerance");
    chebyshev_range    = prm.get_double("Chebyshev smoothing range");
    rebuild            = rebuilds.at(prm.get("Rebuild preconditioner"));
    rebuild_iterations = prm.get_integer("Rebuild iterations");
    prm.leave_subsection();
  }



  LinearSolverParameters::Preconditioner
  LinearSolverParameters::resolve(const Preconditioner choice,
                                  const bool           steady)
  {
    if (choice != Preconditioner::automatic)
      return choice;
    return steady ? Preconditioner::ilu : Preconditioner::amg;
  }



  std::string
  LinearSolverParameters::name(const Preconditioner choice)
  {
    switch (choice)
      {
        case Preconditioner::automatic:
          return "auto";
        case Preconditioner::ilu:
          return "ilu";
        case Preconditioner::amg:
          return "amg";
        case Preconditioner::lu:
          return "lu";
        case Preconditioner::block:
          return "block";
        case Preconditioner::p_multigrid:
          return "p-multigrid";
      }
    return "?";
  }



  namespace
  {
    /// ML settings of the .prm (one cycle, KLU on the coarsest level).
    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData
    amg_data(const LinearSolverParameters &params,
             const bool                    higher_order,
             const bool                    elliptic,
             const std::string            &smoother)
    {
      dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic              = elliptic;
      data.higher_order_elements = higher_order;
      data.n_cycles              = 1;
      data.w_cycle               = params.amg_w_cycle;
      data.aggregation_threshold = params.amg_threshold;
      data.smoother_sweeps       = params.amg_smoother_sweeps;
      data.smoother_overlap      = 0;
      data.smoother_type         = smoother.c_str();
      data.coarse_type           = "Amesos-KLU";
      data.output_details        = false;
      return data;
    }

    /// Ifpack ILU(k) settings of the .prm, with the diagonal factor
    /// @p rthresh (ILU relative threshold or the raised one).
    dealii::TrilinosWrappers::PreconditionILU::AdditionalData
    ilu_data(const LinearSolverParameters &params, const double rthresh)
    {
      return dealii::TrilinosWrappers::PreconditionILU::AdditionalData(
        params.ilu_fill, params.ilu_athresh, rthresh, params.ilu_overlap);
    }

    /// Sparse LU of a (possibly older) Jacobian used as preconditioner.
    class PreconditionLU : public dealii::TrilinosWrappers::PreconditionBase
    {
    public:
      PreconditionLU(const dealii::TrilinosWrappers::SparseMatrix &matrix,
                     const std::string                            &package)
        : control(1, 0)
        , solver(
            control,
            dealii::TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                                   package))
      {
        solver.initialize(matrix);
      }

      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const override
      {
        solver.solve(dst, src);
      }

    private:
      dealii::SolverControl                          control;
      mutable dealii::TrilinosWrappers::SolverDirect solver;
    };

    /// The operator as deal.II's solvers take it.
    struct FunctionOperator
    {
      const LinearSolver::Operator &op;

      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const
      {
        op(dst, src);
      }
    };

    /// A + sum_j c_j v_j v_j^T
    struct LowRankOperator
    {
      const LinearSolver::Operator                 &op;
      const std::vector<LinearSolver::LowRankTerm> &terms;

      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const
      {
        op(dst, src);
        for (const auto &t : terms)
          dst.add(t.coefficient * (*t.vector * src), *t.vector);
      }
    };

    /// Woodbury correction of a preconditioner (or exact inverse) P of the
    /// matrix for the low-rank terms.
    template <typename Inverse>
    class WoodburyInverse
    {
    public:
      WoodburyInverse(const Inverse                                &P,
                      const std::vector<LinearSolver::LowRankTerm> &terms)
        : P(P)
        , terms(terms)
        , k(terms.size())
      {
        if (k == 0)
          return;
        Z.resize(k);
        for (unsigned int j = 0; j < k; ++j)
          {
            Z[j].reinit(*terms[j].vector, true);
            P.vmult(Z[j], *terms[j].vector);
          }
        dealii::FullMatrix<double> S(k, k);
        for (unsigned int i = 0; i < k; ++i)
          {
            for (unsigned int j = 0; j < k; ++j)
              S(i, j) = *terms[i].vector * Z[j];
            S(i, i) += 1.0 / terms[i].coefficient;
          }
        S_inverse.reinit(k, k);
        S_inverse.invert(S);
      }

      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const
      {
        P.vmult(dst, src);
        if (k == 0)
          return;
        dealii::Vector<double> y(k), w(k);
        for (unsigned int j = 0; j < k; ++j)
          y[j] = *terms[j].vector * dst;
        S_inverse.vmult(w, y);
        for (unsigned int j = 0; j < k; ++j)
          dst.add(-w[j], Z[j]);
      }

    private:
      const Inverse                                     &P;
      const std::vector<LinearSolver::LowRankTerm>      &terms;
      const unsigned int                                 k;
      std::vector<dealii::TrilinosWrappers::MPI::Vector> Z;
      dealii::FullMatrix<double>                         S_inverse;
    };

    /// The direct solver as an operator x = A^{-1} b.
    struct DirectInverse
    {
      dealii::TrilinosWrappers::SolverDirect &solver;
      void
      vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
            const dealii::TrilinosWrappers::MPI::Vector &src) const
      {
        solver.solve(dst, src);
      }
    };
  } // namespace



  LinearSolver::LinearSolver(const LinearSolverParameters &params)
    : params(params)
  {}



  void
  LinearSolver::set_constant_modes(const std::vector<std::vector<bool>> &modes,
                                   const bool higher_order_)
  {
    constant_modes = modes;
    higher_order   = higher_order_;
  }



  void
  LinearSolver::set_blocks(const dealii::IndexSet &owned,
                           const dealii::IndexSet &second,
                           const MPI_Comm          comm)
  {
    block_owned  = owned;
    block_second = second;
    block_comm   = comm;
    block.reset();
  }



  void
  LinearSolver::set_two_level(
    const TwoLevelPreconditioner::Levels &levels_,
    const std::vector<std::vector<bool>> &coarse_modes_)
  {
    levels       = levels_;
    coarse_modes = coarse_modes_;
    has_levels   = true;
    multigrid.reset();
  }



  void
  LinearSolver::invalidate()
  {
    valid = false;
    multigrid.reset();
    preconditioner.reset();
    block.reset();
    active = nullptr;
  }



  void
  LinearSolver::build(const dealii::TrilinosWrappers::SparseMatrix &A)
  {
    dealii::Timer timer;
    ++n_setups;
    multigrid.reset(); // (before the coarse preconditioner it points to)
    preconditioner.reset();
    Assert(params.preconditioner !=
             LinearSolverParameters::Preconditioner::automatic,
           dealii::ExcMessage("Preconditioner 'auto' must be resolved by "
                              "LinearSolverParameters::resolve()."));
    using Preconditioner = LinearSolverParameters::Preconditioner;
    if (params.preconditioner == Preconditioner::block)
      {
        AssertThrow(block_comm != MPI_COMM_NULL,
                    dealii::ExcMessage(
                      "Preconditioner 'block' needs a velocity-pressure "
                      "system; this component has one block (use ilu or "
                      "amg)."));
        if (block == nullptr)
          block = std::make_unique<BlockTriangularPreconditioner>(block_owned,
                                                                  block_second,
                                                                  block_comm);
        BlockTriangularPreconditioner::AdditionalData data;
        data.velocity =
          amg_data(params, higher_order, false, params.amg_smoother);
        data.velocity_ilu      = params.block_velocity_ilu;
        data.velocity_ilu_data = ilu_data(params, ilu_shift());
        data.schur =
          amg_data(params, higher_order, true, params.schur_smoother);
        data.compact_schur       = params.compact_schur;
        data.amg_coarse_smoother = params.amg_coarse_smoother;
        data.constant_modes      = constant_modes;
        block->initialize(A, data);
        active = block.get();
        valid  = true;
        setup_time += timer.wall_time();
        return;
      }
    const bool two_levels =
      params.preconditioner == Preconditioner::p_multigrid;
    AssertThrow(!two_levels || (has_levels && current_operator != nullptr),
                dealii::ExcMessage(
                  "Preconditioner 'p-multigrid' needs a coarse level; only "
                  "the fluid with Jacobian operator = matrix-free has one "
                  "(use ilu or amg)."));
    if (params.preconditioner == Preconditioner::ilu)
      {
        auto p = std::make_unique<dealii::TrilinosWrappers::PreconditionILU>();
        p->initialize(A, ilu_data(params, ilu_shift()));
        preconditioner = std::move(p);
      }
    else if (params.preconditioner == Preconditioner::amg || two_levels)
      {
        // (p-multigrid: A is its coarse level's matrix, Q1)
        auto p = std::make_unique<dealii::TrilinosWrappers::PreconditionAMG>();
        auto data           = amg_data(params,
                             higher_order && !two_levels,
                             false,
                             params.amg_smoother);
        data.constant_modes = two_levels ? coarse_modes : constant_modes;
        initialize_amg(*p,
                       A.trilinos_matrix(),
                       data,
                       params.amg_coarse_smoother);
        preconditioner = std::move(p);
      }
    else
      preconditioner =
        std::make_unique<PreconditionLU>(A, params.direct_solver);
    active = preconditioner.get();
    if (two_levels)
      {
        TwoLevelPreconditioner::AdditionalData smoothing;
        smoothing.degree            = params.chebyshev_degree;
        smoothing.pre_degree        = params.chebyshev_pre;
        smoothing.exact_smoothing   = params.chebyshev_exact;
        smoothing.smoothing_range   = params.chebyshev_range;
        smoothing.coarse_iterations = params.coarse_iterations;
        smoothing.coarse_tolerance  = params.coarse_tolerance;
        multigrid = std::make_unique<TwoLevelPreconditioner>();
        multigrid->initialize(
          *current_operator, levels, *preconditioner, A, smoothing);
        active = multigrid.get();
      }
    valid = true;
    setup_time += timer.wall_time();
  }



  NewtonProblem::LinearSolve
  LinearSolver::Result::newton_outcome() const
  {
    NewtonProblem::LinearSolve outcome;
    outcome.iterations = iterations;
    outcome.converged  = converged;
    if (rebuilt)
      outcome.note = " (new preconditioner)";
    if (raised_shift > 0)
      {
        std::ostringstream note;
        note << " (ILU relative threshold raised to " << raised_shift << ")";
        outcome.note += note.str();
      }
    return outcome;
  }



  LinearSolver::Result
  LinearSolver::iterate(const Operator                              &A,
                        dealii::TrilinosWrappers::MPI::Vector       &x,
                        const dealii::TrilinosWrappers::MPI::Vector &b,
                        const unsigned int              max_iterations,
                        const std::vector<LowRankTerm> &low_rank)
  {
    Result        result;
    dealii::Timer timer;
    const double  tol =
      std::max(params.absolute_tolerance, relative_tolerance * b.l2_norm());
    using Vector = dealii::TrilinosWrappers::MPI::Vector;
    dealii::SolverControl control(max_iterations, tol, false, false);
    // (a preconditioner that is not linear, the p-multigrid with a coarse
    // GMRES, needs the flexible variant)
    const bool flexible = multigrid != nullptr && active == multigrid.get() &&
                          multigrid->variable();
    dealii::SolverGMRES<Vector> gmres(
      control,
      dealii::SolverGMRES<Vector>::AdditionalData(params.restart + 2, true));
    dealii::SolverFGMRES<Vector> fgmres(
      control, dealii::SolverFGMRES<Vector>::AdditionalData(params.restart));
    const auto solve = [&](const auto &op, const auto &prec) {
      if (flexible)
        fgmres.solve(op, x, b, prec);
      else
        gmres.solve(op, x, b, prec);
    };
    const unsigned int coarse_before =
      flexible ? multigrid->coarse_iterations() : 0;
    x = 0;
    try
      {
        if (low_rank.empty())
          solve(FunctionOperator{A}, *active);
        else
          {
            const LowRankOperator op{A, low_rank};
            const WoodburyInverse<dealii::TrilinosWrappers::PreconditionBase>
              prec(*active, low_rank);
            solve(op, prec);
          }
        result.converged = true;
      }
    catch (const dealii::SolverControl::NoConvergence &)
      {
        result.converged = false;
      }
    result.iterations = control.last_step();
    if (flexible)
      coarse_iterations += multigrid->coarse_iterations() - coarse_before;
    solve_time += timer.wall_time();
    return result;
  }



  LinearSolver::Result
  LinearSolver::solve(const dealii::TrilinosWrappers::SparseMatrix &A,
                      dealii::TrilinosWrappers::MPI::Vector        &x,
                      const dealii::TrilinosWrappers::MPI::Vector  &b,
                      const bool                                    new_step,
                      const double                                  tolerance,
                      const std::vector<LowRankTerm>               &low_rank)
  {
    relative_tolerance = tolerance;
    if (params.solver == LinearSolverParameters::Solver::direct)
      {
        dealii::Timer                          timer;
        dealii::SolverControl                  control(1, 0);
        dealii::TrilinosWrappers::SolverDirect solver(
          control,
          dealii::TrilinosWrappers::SolverDirect::AdditionalData(
            false, params.direct_solver));
        solver.initialize(A);
        const DirectInverse                  inverse{solver};
        const WoodburyInverse<DirectInverse> woodbury(inverse, low_rank);
        woodbury.vmult(x, b);
        solve_time += timer.wall_time();
        Result r;
        r.converged  = true;
        r.iterations = 1;
        return r;
      }

    return solve_iteratively(
      [&A](dealii::TrilinosWrappers::MPI::Vector       &dst,
           const dealii::TrilinosWrappers::MPI::Vector &src) {
        A.vmult(dst, src);
      },
      [&A]() -> const dealii::TrilinosWrappers::SparseMatrix & { return A; },
      x,
      b,
      new_step,
      low_rank);
  }



  LinearSolver::Result
  LinearSolver::solve(
    const Operator &op,
    const std::function<const dealii::TrilinosWrappers::SparseMatrix &()>
                                                &matrix_for_preconditioner,
    dealii::TrilinosWrappers::MPI::Vector       &x,
    const dealii::TrilinosWrappers::MPI::Vector &b,
    const bool                                   new_step,
    const double                                 tolerance,
    const std::vector<LowRankTerm>              &low_rank)
  {
    AssertThrow(params.solver == LinearSolverParameters::Solver::gmres,
                dealii::ExcMessage(
                  "A matrix-free operator needs the iterative solver."));
    relative_tolerance = tolerance;
    return solve_iteratively(
      op, matrix_for_preconditioner, x, b, new_step, low_rank);
  }



  LinearSolver::Result
  LinearSolver::solve_iteratively(
    const Operator &A,
    const std::function<const dealii::TrilinosWrappers::SparseMatrix &()>
                                                &matrix_for_preconditioner,
    dealii::TrilinosWrappers::MPI::Vector       &x,
    const dealii::TrilinosWrappers::MPI::Vector &b,
    const bool                                   new_step,
    const std::vector<LowRankTerm>              &low_rank)
  {
    using Rebuild    = LinearSolverParameters::Rebuild;
    current_operator = &A;
    if (multigrid != nullptr)
      multigrid->set_operator(A);
    bool rebuild =
      !valid || params.rebuild == Rebuild::always ||
      (params.rebuild == Rebuild::every_step && new_step) ||
      (params.rebuild == Rebuild::adaptive &&
       (last_failed || last_iterations > params.rebuild_iterations));
    if (rebuild)
      build(matrix_for_preconditioner());
    // With a reused preconditioner, give up early (at twice the rebuild
    // threshold) rather than iterate to the limit with a stale one.
    Result r  = iterate(A,
                       x,
                       b,
                       rebuild ? params.max_iterations :
                                  std::min(params.max_iterations,
                                          2 * params.rebuild_iterations),
                       low_rank);
    r.rebuilt = rebuild;
    // (the iterations of the last attempt decide the next rebuild)
    unsigned int last_attempt = r.iterations;
    const auto   retry        = [&]() {
      const unsigned int spent = r.iterations;
      build(matrix_for_preconditioner());
      r            = iterate(A, x, b, params.max_iterations, low_rank);
      last_attempt = r.iterations;
      r.iterations += spent;
      r.rebuilt = true;
    };
    // A stale preconditioner may be the reason: rebuild and retry once.
    if (!r.converged && !rebuild)
      retry();
    // A fresh ILU that fails (a pivot near zero gives a useless or
    // non-finite factorization: GMRES stagnates or stops at a NaN) is
    // rebuilt with the excess of its diagonal factor over 1 doubled
    // (1 -> 1.02 -> 1.04 -> 1.08), which then stays for the rest of the run.
    for (unsigned int raise = 0; !r.converged && uses_ilu() && raise < 3;
         ++raise)
      {
        shift = ilu_shift() <= 1 ? 1.02 : 1 + 2 * (ilu_shift() - 1);
        ++n_shift_increases;
        retry();
        r.raised_shift = ilu_shift();
      }
    last_iterations = last_attempt;
    last_failed     = !r.converged;
    return r;
  }



  bool
  LinearSolver::uses_ilu() const
  {
    using Preconditioner = LinearSolverParameters::Preconditioner;
    return params.preconditioner == Preconditioner::ilu ||
           (params.preconditioner == Preconditioner::block &&
            params.block_velocity_ilu);
  }
} // namespace valvefsi
