#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_index_access.h>

#include <valvefsi/linear_algebra/block_preconditioner.h>
#include <valvefsi/linear_algebra/trilinos_setup.h>

#include <EpetraExt_MatrixMatrix.h>
#include <Epetra_Vector.h>

#include <cmath>

namespace valvefsi
{
  BlockTriangularPreconditioner::BlockTriangularPreconditioner(
    const dealii::IndexSet &owned,
    const dealii::IndexSet &second,
    const MPI_Comm          comm)
    : comm(comm)
    , n_owned(owned.n_elements())
  {
    row_block.resize(n_owned);
    row_index.resize(n_owned);
    unsigned int k = 0;
    for (const auto i : owned)
      {
        const unsigned int b = second.is_element(i) ? 1 : 0;
        row_block[k]         = b;
        row_index[k]         = positions[b].size();
        positions[b].push_back(k);
        ++k;
      }
    for (unsigned int b = 0; b < 2; ++b)
      {
        const unsigned long long n      = positions[b].size();
        unsigned long long       offset = 0, total = 0;
        MPI_Exscan(&n, &offset, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
        if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
          offset = 0;
        MPI_Allreduce(&n, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
        partitioning[b] = dealii::IndexSet(total);
        partitioning[b].add_range(offset, offset + n);
        partitioning[b].compress();
        maps[b] = std::make_unique<Epetra_Map>(
          partitioning[b].make_trilinos_map(comm, false));
        r[b].reinit(partitioning[b], comm);
        x[b].reinit(partitioning[b], comm);
        for (unsigned int j = 0; j < n_owned; ++j)
          if (row_block[j] == b)
            row_index[j] += offset;
      }
    t0.reinit(partitioning[0], comm);
  }



  void
  BlockTriangularPreconditioner::make_plan(const Epetra_CrsMatrix &A)
  {
    // The block and compressed index of every column the local rows touch:
    // owned rows know theirs, the others come from their owners.
    const Epetra_Map &columns = A.ColMap();
    const int         n_cols  = columns.NumMyElements();
    dealii::IndexSet  owned(A.NumGlobalRows());
    for (int k = 0; k < A.RowMap().NumMyElements(); ++k)
      owned.add_index(dealii::TrilinosWrappers::global_index(A.RowMap(), k));
    owned.compress();
    dealii::IndexSet relevant(A.NumGlobalRows());
    for (int c = 0; c < n_cols; ++c)
      relevant.add_index(dealii::TrilinosWrappers::global_index(columns, c));
    relevant.add_indices(owned);
    relevant.compress();

    dealii::TrilinosWrappers::MPI::Vector code(owned, comm);
    unsigned int                          k = 0;
    for (const auto i : owned)
      {
        code[i] = 2.0 * row_index[k] + row_block[k];
        ++k;
      }
    code.compress(dealii::VectorOperation::insert);
    dealii::TrilinosWrappers::MPI::Vector ghosted(owned, relevant, comm);
    ghosted = code;

    column_block.resize(n_cols);
    column_index.resize(n_cols);
    for (int c = 0; c < n_cols; ++c)
      {
        const double v =
          ghosted(dealii::TrilinosWrappers::global_index(columns, c));
        const long long n = std::llround(v);
        column_block[c]   = n % 2;
        column_index[c]   = n / 2;
      }
    planned_for     = &columns;
    planned_entries = A.NumMyNonzeros();
    for (auto &row : blocks)
      for (auto &b : row)
        b.reset();
    velocity_matrix.clear();
  }



  Epetra_CrsMatrix &
  BlockTriangularPreconditioner::velocity_block()
  {
    if (blocks[0][0] != nullptr)
      return *blocks[0][0];
    Assert(velocity_matrix.m() > 0, dealii::ExcInternalError());
    // (the wrapper gives only const access to its Epetra matrix; its values
    // are replaced in place, on the same pattern, before the ILU that reads
    // them is built again)
    return const_cast<Epetra_CrsMatrix &>(velocity_matrix.trilinos_matrix());
  }



  void
  BlockTriangularPreconditioner::extract(const Epetra_CrsMatrix &A)
  {
    const bool fresh = blocks[1][1] == nullptr;
    if (fresh)
      for (unsigned int b = 0; b < 2; ++b)
        for (unsigned int c = 0; c < 2; ++c)
          blocks[b][c] =
            std::make_unique<Epetra_CrsMatrix>(Copy, *maps[b], 0, false);
    std::array<std::array<Epetra_CrsMatrix *, 2>, 2> target{
      {{{&velocity_block(), blocks[0][1].get()}},
       {{blocks[1][0].get(), blocks[1][1].get()}}}};
    // (a rebuild replaces every entry: each is one entry of a monolithic row)

    std::array<std::vector<double>, 2> values;
    std::array<std::vector<int>, 2>    indices;
    unsigned int                       k = 0;
    for (int lr = 0; lr < A.NumMyRows(); ++lr, ++k)
      {
        int     n;
        double *v;
        int    *cols;
        A.ExtractMyRowView(lr, n, v, cols);
        for (unsigned int c = 0; c < 2; ++c)
          {
            values[c].clear();
            indices[c].clear();
          }
        for (int j = 0; j < n; ++j)
          {
            const unsigned int c = column_block[cols[j]];
            values[c].push_back(v[j]);
            indices[c].push_back(column_index[cols[j]]);
          }
        const unsigned int b   = row_block[k];
        int                row = row_index[k];
        for (unsigned int c = 0; c < 2; ++c)
          if (!values[c].empty())
            {
              const int err =
                fresh ? target[b][c]->InsertGlobalValues(row,
                                                         values[c].size(),
                                                         values[c].data(),
                                                         indices[c].data()) :
                        target[b][c]->ReplaceGlobalValues(row,
                                                          values[c].size(),
                                                          values[c].data(),
                                                          indices[c].data());
              AssertThrow(err >= 0,
                          dealii::ExcMessage(
                            "Copying a block of the matrix failed (Epetra "
                            "error " +
                            std::to_string(err) + ")."));
            }
      }
    if (fresh)
      for (unsigned int b = 0; b < 2; ++b)
        for (unsigned int c = 0; c < 2; ++c)
          blocks[b][c]->FillComplete(*maps[c], *maps[b]);
  }



  void
  BlockTriangularPreconditioner::make_schur(const bool compact)
  {
    // P = C diag(A)^{-1} B
    Epetra_Vector d_inverse(*maps[0]);
    velocity_block().ExtractDiagonalCopy(d_inverse);
    for (int i = 0; i < d_inverse.MyLength(); ++i)
      d_inverse[i] = d_inverse[i] != 0 ? 1.0 / d_inverse[i] : 1.0;
    Epetra_CrsMatrix scaled(*blocks[0][1]);
    scaled.LeftScale(d_inverse);
    Epetra_CrsMatrix product(Copy, *maps[1], 0);
    const int        err = EpetraExt::MatrixMatrix::Multiply(
      *blocks[1][0], false, scaled, false, product, true);
    AssertThrow(err == 0,
                dealii::ExcMessage(
                  "The product for the Schur complement failed (EpetraExt "
                  "error " +
                  std::to_string(err) + ")."));

    if (!compact)
      {
        Epetra_CrsMatrix *sum = nullptr;
        EpetraExt::MatrixMatrix::Add(
          *blocks[1][1], false, 1.0, product, false, -1.0, sum);
        sum->FillComplete(*maps[1], *maps[1]);
        schur.reset(sum);
        return;
      }

    // D - P on the pattern of D, the rest of each row of P on the diagonal.
    schur = std::make_unique<Epetra_CrsMatrix>(*blocks[1][1]);
    const Epetra_Map &s_cols = schur->ColMap();
    const Epetra_Map &p_cols = product.ColMap();
    std::vector<int>  place(s_cols.NumMyElements(), -1);
    for (int lr = 0; lr < schur->NumMyRows(); ++lr)
      {
        int     ns, np;
        double *vs, *vp;
        int    *cs, *cp;
        schur->ExtractMyRowView(lr, ns, vs, cs);
        const int diagonal_gid = maps[1]->GID(lr);
        int       diagonal     = -1;
        for (int j = 0; j < ns; ++j)
          {
            place[cs[j]] = j;
            if (s_cols.GID(cs[j]) == diagonal_gid)
              diagonal = j;
          }
        const int p_row = product.RowMap().LID(diagonal_gid);
        if (p_row >= 0)
          {
            product.ExtractMyRowView(p_row, np, vp, cp);
            for (int j = 0; j < np; ++j)
              {
                const int lid = s_cols.LID(p_cols.GID(cp[j]));
                const int at  = lid >= 0 ? place[lid] : -1;
                if (at >= 0)
                  vs[at] -= vp[j];
                else if (diagonal >= 0)
                  vs[diagonal] -= vp[j];
              }
          }
        for (int j = 0; j < ns; ++j)
          place[cs[j]] = -1;
      }
  }



  std::vector<std::vector<bool>>
  BlockTriangularPreconditioner::block_modes(
    const std::vector<std::vector<bool>> &modes,
    const unsigned int                    block) const
  {
    std::vector<std::vector<bool>> result;
    for (const auto &m : modes)
      {
        if (m.size() != n_owned)
          continue;
        std::vector<bool> restricted(positions[block].size());
        unsigned int      any = 0;
        for (unsigned int i = 0; i < restricted.size(); ++i)
          {
            restricted[i] = m[positions[block][i]];
            any |= restricted[i] ? 1 : 0;
          }
        if (dealii::Utilities::MPI::max(any, comm) > 0)
          result.push_back(std::move(restricted));
      }
    return result;
  }



  void
  BlockTriangularPreconditioner::initialize(
    const dealii::TrilinosWrappers::SparseMatrix &matrix,
    const AdditionalData                         &data)
  {
    const Epetra_CrsMatrix &A = matrix.trilinos_matrix();
    AssertThrow(static_cast<unsigned int>(A.NumMyRows()) == n_owned,
                dealii::ExcMessage("The matrix of the block preconditioner "
                                   "has other rows than its split."));
    // The old preconditioners refer to the matrices replaced below.
    velocity.reset();
    schur_amg.clear();
    if (planned_for != &A.ColMap() || planned_entries != A.NumMyNonzeros())
      make_plan(A);
    extract(A);
    make_schur(data.compact_schur);

    if (data.velocity_ilu)
      {
        auto p = std::make_unique<dealii::TrilinosWrappers::PreconditionILU>();
        if (blocks[0][0] != nullptr)
          {
            // the first build: A moves into the wrapper ILU needs
            velocity_matrix.reinit(*blocks[0][0], true);
            blocks[0][0].reset();
          }
        p->initialize(velocity_matrix, data.velocity_ilu_data);
        velocity = std::move(p);
      }
    else
      {
        auto velocity_data           = data.velocity;
        velocity_data.constant_modes = block_modes(data.constant_modes, 0);
        auto p = std::make_unique<dealii::TrilinosWrappers::PreconditionAMG>();
        initialize_amg(*p,
                       *blocks[0][0],
                       velocity_data,
                       data.amg_coarse_smoother);
        velocity = std::move(p);
      }
    auto schur_data           = data.schur;
    schur_data.constant_modes = block_modes(data.constant_modes, 1);
    initialize_amg(schur_amg, *schur, schur_data, data.amg_coarse_smoother);
  }



  void
  BlockTriangularPreconditioner::vmult(
    dealii::TrilinosWrappers::MPI::Vector       &dst,
    const dealii::TrilinosWrappers::MPI::Vector &src) const
  {
    const double *s = src.begin();
    for (unsigned int b = 0; b < 2; ++b)
      {
        double *rb = r[b].begin();
        for (unsigned int i = 0; i < positions[b].size(); ++i)
          rb[i] = s[positions[b][i]];
      }
    schur_amg.vmult(x[1], r[1]);
    blocks[0][1]->Multiply(false, x[1].trilinos_vector(), t0.trilinos_vector());
    r[0] -= t0;
    velocity->vmult(x[0], r[0]);
    double *d = dst.begin();
    for (unsigned int b = 0; b < 2; ++b)
      {
        const double *xb = x[b].begin();
        for (unsigned int i = 0; i < positions[b].size(); ++i)
          d[positions[b][i]] = xb[i];
      }
  }



  std::array<dealii::types::global_dof_index, 2>
  BlockTriangularPreconditioner::block_sizes() const
  {
    return {partitioning[0].size(), partitioning[1].size()};
  }



  dealii::types::global_dof_index
  BlockTriangularPreconditioner::schur_entries() const
  {
    return schur == nullptr ? 0 : schur->NumGlobalNonzeros();
  }
} // namespace valvefsi
