#ifndef valvefsi_linear_algebra_block_preconditioner_h
#define valvefsi_linear_algebra_block_preconditioner_h

#include <deal.II/base/index_set.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>

#include <array>
#include <memory>
#include <vector>

namespace valvefsi
{
  /**
   * Block upper-triangular preconditioner of a two-block monolithic matrix
   *
   *   J = [ A  B ]      P = [ A  B ]      P^{-1} [f; g]:  p = S^{-1} g,
   *       [ C  D ]          [ 0  S ]                      u = A^{-1} (f - B p)
   *
   * (Elman, Silvester, Wathen), with block 0 the velocity (of the fluid and
   * of a conforming wall) and block 1 the pressure. A^{-1} and S^{-1} are one
   * AMG cycle each (ML; or ILU for A), S the SIMPLE approximation of the
   * Schur complement, S = D - C diag(A)^{-1} B, in which D holds the pressure
   * stabilization. With 'compact' the product is kept only on the pattern of
   * D and the dropped entries are added to the diagonal (row sums kept): the
   * Schur matrix then costs what D costs instead of the wider stencil of
   * the product (for Q2 in 3D, 125 instead of 729 entries per row).
   *
   * The blocks are copied out of the monolithic matrix; the copy plan (the
   * block and the compressed index of every column) is made once per
   * sparsity pattern and reused by later rebuilds.
   */
  class BlockTriangularPreconditioner
    : public dealii::TrilinosWrappers::PreconditionBase
  {
  public:
    struct AdditionalData
    {
      /// AMG of the velocity block (its constant modes are taken from
      /// @p constant_modes of the monolithic unknowns).
      dealii::TrilinosWrappers::PreconditionAMG::AdditionalData velocity;
      /// ILU instead of AMG on the velocity block
      bool velocity_ilu = false;
      dealii::TrilinosWrappers::PreconditionILU::AdditionalData
        velocity_ilu_data;
      /// AMG of the Schur complement approximation
      dealii::TrilinosWrappers::PreconditionAMG::AdditionalData schur;
      /// keep the product only on the pattern of D (see above)
      bool compact_schur = true;
      /// constant modes of the monolithic unknowns, per locally owned row
      std::vector<std::vector<bool>> constant_modes;
      /// smoother of the AMGs' coarse levels (initialize_amg(); empty: the
      /// fine level's)
      std::string amg_coarse_smoother;
    };

    /**
     * @p owned: the locally owned rows of the monolithic matrix; @p second:
     * the unknowns of block 1 (any set that contains the owned ones).
     */
    BlockTriangularPreconditioner(const dealii::IndexSet &owned,
                                  const dealii::IndexSet &second,
                                  const MPI_Comm          comm);

    /// Copy the blocks out of @p matrix and build both preconditioners.
    void
    initialize(const dealii::TrilinosWrappers::SparseMatrix &matrix,
               const AdditionalData                         &data);

    void
    vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
          const dealii::TrilinosWrappers::MPI::Vector &src) const override;

    /// Global sizes of the two blocks.
    std::array<dealii::types::global_dof_index, 2>
    block_sizes() const;

    /// Stored entries of the Schur complement approximation (all ranks).
    dealii::types::global_dof_index
    schur_entries() const;

  private:
    void
    make_plan(const Epetra_CrsMatrix &matrix);

    void
    extract(const Epetra_CrsMatrix &matrix);

    void
    make_schur(const bool compact);

    /**
     * The velocity block A: blocks[0][0], or, once the velocity ILU was
     * built, the matrix it was built from (velocity_matrix), into which
     * later rebuilds copy A directly, so that A is stored once.
     */
    Epetra_CrsMatrix &
    velocity_block();

    std::vector<std::vector<bool>>
    block_modes(const std::vector<std::vector<bool>> &modes,
                const unsigned int                    block) const;

    const MPI_Comm     comm;
    const unsigned int n_owned;
    /// block of each locally owned row, and its local index in the block
    std::vector<unsigned char>                 row_block;
    std::vector<int>                           row_index;
    std::array<std::vector<unsigned int>, 2>   positions;
    std::array<dealii::IndexSet, 2>            partitioning;
    std::array<std::unique_ptr<Epetra_Map>, 2> maps;

    /// per local column of the monolithic matrix: block, compressed index
    const Epetra_Map          *planned_for     = nullptr;
    int                        planned_entries = -1;
    std::vector<unsigned char> column_block;
    std::vector<int>           column_index;

    /// blocks [b][c] and the Schur approximation
    std::array<std::array<std::unique_ptr<Epetra_CrsMatrix>, 2>, 2> blocks;
    std::unique_ptr<Epetra_CrsMatrix>                               schur;
    /// a copy of block 0 for ILU (which takes only deal.II matrices)
    dealii::TrilinosWrappers::SparseMatrix velocity_matrix;

    std::unique_ptr<dealii::TrilinosWrappers::PreconditionBase> velocity;
    dealii::TrilinosWrappers::PreconditionAMG                   schur_amg;

    mutable std::array<dealii::TrilinosWrappers::MPI::Vector, 2> r, x;
    mutable dealii::TrilinosWrappers::MPI::Vector                t0;
  };
} // namespace valvefsi

#endif
