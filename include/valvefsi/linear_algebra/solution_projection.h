#ifndef valvefsi_linear_algebra_solution_projection_h
#define valvefsi_linear_algebra_solution_projection_h

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace valvefsi
{
  /**
   * Initial guesses for a sequence of solves K x = b with one symmetric
   * positive definite matrix K and changing right-hand sides (Fischer,
   * "Projection techniques for iterative solution of Ax = b with successive
   * right-hand sides", Comput. Methods Appl. Mech. Engrg. 163, 1998).
   *
   * The object keeps a K-orthonormal basis q_1 .. q_L of the last
   * solutions and their images K q_k. The guess for a new b is the
   * K-orthogonal projection of the solution onto their span,
   *   x_0 = sum_k q_k (q_k . b),
   * i.e. the best approximation from the span in the energy norm; the
   * iterative solver then only removes the part of the solution outside it.
   * After the solve, add() orthogonalizes the solution against the basis
   * (one product with K) and appends it; a full basis restarts from the
   * newest solution. A solution that the basis already represents (a
   * boundary motion that is a multiple of an earlier one) is not added.
   *
   * The basis belongs to one matrix: call clear() when K changes.
   */
  class SolutionProjection
  {
  public:
    /// At most @p max_vectors basis vectors (0: no projection).
    explicit SolutionProjection(const unsigned int max_vectors = 0);

    /// The number of basis vectors held.
    unsigned int
    size() const;

    /// Forget the basis (the matrix changed).
    void
    clear();

    /**
     * The projected guess for the right-hand side @p b into @p x (zero with
     * an empty basis).
     */
    void
    guess(const dealii::TrilinosWrappers::MPI::Vector &b,
          dealii::TrilinosWrappers::MPI::Vector       &x) const;

    /// Append the solution @p x of K x = b (a no-op when max_vectors = 0).
    void
    add(const dealii::TrilinosWrappers::SparseMatrix &K,
        const dealii::TrilinosWrappers::MPI::Vector  &x);

  private:
    unsigned int                                       max_vectors;
    std::vector<dealii::TrilinosWrappers::MPI::Vector> q;  ///< basis
    std::vector<dealii::TrilinosWrappers::MPI::Vector> kq; ///< K q
  };
} // namespace valvefsi

#endif
