#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <valvefsi/coupling/immersed_point_location.h>

#include <algorithm>
#include <tuple>

namespace valvefsi
{
  template <int dim>
  ImmersedPointLocation<dim>::ImmersedPointLocation(
    const dealii::Triangulation<dim> &triangulation,
    const MPI_Comm                    comm,
    const double                      tolerance)
    : triangulation(triangulation)
    , comm(comm)
    , tolerance(tolerance)
  {}



  template <int dim>
  bool
  ImmersedPointLocation<dim>::update(
    const std::vector<dealii::Point<dim>> &points,
    const dealii::Mapping<dim>            &mapping,
    const bool                             incremental)
  {
    if (incremental && valid && found.size() == points.size() &&
        update_reference_points(points, mapping))
      {
        ++incremental_updates;
        return false;
      }
    locate_fully(points, mapping);
    return true;
  }



  template <int dim>
  void
  ImmersedPointLocation<dim>::locate_fully(
    const std::vector<dealii::Point<dim>> &points,
    const dealii::Mapping<dim>            &mapping)
  {
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const std::size_t  n       = points.size();
    const std::size_t  begin   = n * rank / n_ranks;
    const std::size_t  end     = n * (rank + 1) / n_ranks;

    const std::vector<dealii::Point<dim>> chunk(points.begin() + begin,
                                                points.begin() + end);
    std::vector<unsigned int>             chunk_index(end - begin);
    for (std::size_t i = begin; i < end; ++i)
      chunk_index[i - begin] = i;

    dealii::Utilities::MPI::RemotePointEvaluation<dim> rpe(tolerance, true);
    rpe.reinit(chunk, triangulation, mapping);

    // the owners of the cells learn the global indices of their points
    std::vector<std::tuple<unsigned int, unsigned int, dealii::Point<dim>>>
                              entries;
    std::vector<unsigned int> buffer;
    rpe.template process_and_evaluate<unsigned int>(
      chunk_index,
      buffer,
      [&](const dealii::ArrayView<const unsigned int> &values,
          const typename dealii::Utilities::MPI::RemotePointEvaluation<
            dim>::CellData &cell_data) {
        for (unsigned int k = 0; k < cell_data.cells.size(); ++k)
          {
            const typename dealii::Triangulation<dim>::active_cell_iterator
              cell(&triangulation,
                   cell_data.cells[k].first,
                   cell_data.cells[k].second);
            for (unsigned int j = cell_data.reference_point_ptrs[k];
                 j < cell_data.reference_point_ptrs[k + 1];
                 ++j)
              entries.emplace_back(cell->active_cell_index(),
                                   values[j],
                                   cell_data.reference_point_values[j]);
          }
      });
    build(entries);

    // which points were found: every point is in at most one cell
    std::vector<unsigned int> count(n, 0);
    for (const unsigned int i : local_index)
      count[i] = 1;
    dealii::Utilities::MPI::sum(count, comm, count);
    found.assign(n, 0);
    outside = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        found[i] = count[i] > 0;
        outside += count[i] == 0;
      }
    ++full_locations;
    valid = true;
  }



  template <int dim>
  bool
  ImmersedPointLocation<dim>::update_reference_points(
    const std::vector<dealii::Point<dim>> &points,
    const dealii::Mapping<dim>            &mapping)
  {
    bool                            ok = true;
    std::vector<dealii::Point<dim>> updated(local_reference.size());
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        if (!ok)
          break;
        const unsigned int c = cell->active_cell_index();
        if (!cell->is_locally_owned() || !has_points(c))
          continue;
        for (unsigned int j = cell_ptr[c]; j < cell_ptr[c + 1]; ++j)
          {
            try
              {
                updated[j] =
                  mapping.transform_real_to_unit_cell(cell,
                                                      points[local_index[j]]);
              }
            catch (
              const typename dealii::Mapping<dim>::ExcTransformationFailed &)
              {
                ok = false;
                break;
              }
            if (!dealii::GeometryInfo<dim>::is_inside_unit_cell(updated[j],
                                                                tolerance))
              {
                ok = false;
                break;
              }
          }
      }
    ok = dealii::Utilities::MPI::min(ok ? 1 : 0, comm) == 1;
    if (ok)
      local_reference.swap(updated);
    return ok;
  }



  template <int dim>
  void
  ImmersedPointLocation<dim>::build(
    std::vector<std::tuple<unsigned int, unsigned int, dealii::Point<dim>>>
      &entries)
  {
    std::sort(entries.begin(), entries.end(), [](const auto &a, const auto &b) {
      return std::make_pair(std::get<0>(a), std::get<1>(a)) <
             std::make_pair(std::get<0>(b), std::get<1>(b));
    });
    const unsigned int n_cells = triangulation.n_active_cells();
    cell_ptr.assign(n_cells + 1, 0);
    local_index.resize(entries.size());
    local_reference.resize(entries.size());
    cells_with_points.clear();
    for (std::size_t j = 0; j < entries.size(); ++j)
      {
        const unsigned int c = std::get<0>(entries[j]);
        ++cell_ptr[c + 1];
        if (cells_with_points.empty() || cells_with_points.back() != c)
          cells_with_points.push_back(c);
        local_index[j]     = std::get<1>(entries[j]);
        local_reference[j] = std::get<2>(entries[j]);
      }
    for (unsigned int c = 0; c < n_cells; ++c)
      cell_ptr[c + 1] += cell_ptr[c];
  }



  template class ImmersedPointLocation<2>;
  template class ImmersedPointLocation<3>;
} // namespace valvefsi
