#ifndef valvefsi_linear_algebra_two_level_preconditioner_h
#define valvefsi_linear_algebra_two_level_preconditioner_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>

namespace valvefsi
{
  /**
   * A two-level preconditioner of an operator A that has no matrix (the
   * matrix-free Q_k Jacobian), with a coarse space whose matrix is
   * assembled (the Q1 equations on the same cells, a polynomial
   * multigrid of two levels). One application to b is
   *
   *   x  = S_pre(b, 0)                   pre-smoothing (optional)
   *   x += P C^{-1} R (b - A x)          coarse correction
   *   x  = S_post(b, x)                  post-smoothing
   *
   * with R, P the restriction and prolongation of the component, C^{-1}
   * one application of a preconditioner of the coarse matrix (ML AMG) and
   * S the Chebyshev iteration of the given degree on D^{-1} A (D the
   * diagonal of A) for the interval [lambda / range, 1.2 lambda], lambda
   * the largest eigenvalue of D^{-1} A estimated by power iteration when
   * the preconditioner is built; S's products (and the estimate) may use
   * a cheaper approximation of A that the component provides
   * (Levels::smoothing_operator). Without pre-smoothing the cycle starts
   * with x = P C^{-1} R b. An application costs pre_degree + degree
   * products with A; the smoothers need no matrix and do not depend on
   * the partition, so that only the coarse level's AMG does.
   *
   * With AdditionalData::coarse_iterations = 0 it is linear in b (a
   * fixed polynomial, a fixed coarse preconditioner), so plain GMRES
   * applies. With coarse_iterations > 0, C^{-1} is instead up to that
   * many GMRES iterations on the coarse matrix, preconditioned by the
   * coarse preconditioner, to coarse_tolerance relative to |R r|: a
   * closer coarse solve (its quality then does not fall with the mesh
   * size the way one AMG cycle's does), but it depends on b, and the
   * outer solver must be flexible (variable() says so).
   */
  class TwoLevelPreconditioner
    : public dealii::TrilinosWrappers::PreconditionBase
  {
  public:
    using Vector   = dealii::TrilinosWrappers::MPI::Vector;
    using Operator = std::function<void(Vector &, const Vector &)>;

    /// What the component provides: the transfer and the diagonal.
    struct Levels
    {
      /// dst (coarse, owned) = R src (fine, owned)
      Operator restrict_to_coarse;
      /// dst (fine, owned) = P src (coarse, owned)
      Operator prolongate;
      /// dst (fine, owned) = diag(A) at the current linearization; rows
      /// that A maps to themselves (constrained unknowns) may have any
      /// positive entry
      std::function<void(Vector &)> diagonal;
      /// optional: a cheaper approximation of A for the smoothers'
      /// products (empty: A)
      Operator smoothing_operator;
      /// locally owned unknowns of the two levels
      dealii::IndexSet fine_owned, coarse_owned;
      MPI_Comm         comm = MPI_COMM_SELF;
    };

    struct AdditionalData
    {
      unsigned int degree     = 3; ///< of the post-smoother (>= 1)
      unsigned int pre_degree = 0; ///< of the pre-smoother (0: none)
      /// smooth with A even where Levels::smoothing_operator is given
      bool         exact_smoothing  = false;
      double       smoothing_range  = 10; ///< lambda_max / lambda_min
      unsigned int power_iterations = 15;
      /// 0: C^{-1} is one application of the coarse preconditioner;
      /// n > 0: at most n GMRES iterations on the coarse matrix
      unsigned int coarse_iterations = 0;
      /// relative residual reduction of the coarse GMRES
      double coarse_tolerance = 1e-2;
    };

    /**
     * Build from the operator @p fine (used here for the eigenvalue
     * estimate and in vmult() until set_operator() changes it), the
     * component's @p levels and @p coarse, a preconditioner built from
     * the coarse matrix @p coarse_matrix (used only with
     * AdditionalData::coarse_iterations > 0). @p levels, @p coarse and
     * @p coarse_matrix must outlive this object or the next initialize().
     */
    void
    initialize(const Operator                                   &fine,
               const Levels                                     &levels,
               const dealii::TrilinosWrappers::PreconditionBase &coarse,
               const dealii::TrilinosWrappers::SparseMatrix     &coarse_matrix,
               const AdditionalData                             &data);
    /// Whether an application depends on its argument other than linearly
    /// (the coarse GMRES): the outer Krylov method must then be flexible.
    bool
    variable() const
    {
      return data.coarse_iterations > 0;
    }
    /// Coarse GMRES iterations since initialize().
    unsigned int
    coarse_iterations() const
    {
      return coarse_steps;
    }

    /// The operator of the current solve (the same linearization point as
    /// the diagonal or a later one).
    void
    set_operator(const Operator &fine);

    void
    vmult(Vector &dst, const Vector &src) const override;

    /// The estimate of the largest eigenvalue of D^{-1} A.
    double
    largest_eigenvalue() const
    {
      return lambda_max;
    }

  private:
    /// x = S(b, x) with a Chebyshev polynomial of @p degree, @p zero_start:
    /// x is zero on entry.
    void
    smooth(Vector            &x,
           const Vector      &b,
           const unsigned int degree,
           const bool         zero_start) const;

    /// ec = C^{-1} rc
    void
    coarse_solve() const;
    /// The operator of the smoothers' products.
    const Operator &
    smoothing_operator() const;

    const Operator                                   *op            = nullptr;
    const Levels                                     *levels        = nullptr;
    const dealii::TrilinosWrappers::PreconditionBase *coarse        = nullptr;
    const dealii::TrilinosWrappers::SparseMatrix     *coarse_matrix = nullptr;
    mutable unsigned int                              coarse_steps  = 0;
    AdditionalData                                    data;
    Vector                                            inverse_diagonal;
    double                                            lambda_max = 1;
    mutable Vector                                    r, d, t;
    mutable Vector                                    rc, ec;
  };
} // namespace valvefsi

#endif
