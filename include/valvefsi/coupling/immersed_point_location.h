#ifndef valvefsi_coupling_immersed_point_location_h
#define valvefsi_coupling_immersed_point_location_h

#include <deal.II/base/mpi_remote_point_evaluation.h>
#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping.h>

#include <memory>
#include <vector>

namespace valvefsi
{
  /**
   * Where the points of an immersed surface lie in the fluid mesh: for
   * every locally owned cell the points inside it (their global index and
   * reference coordinates), every point in exactly one cell of one rank.
   *
   * The points are replicated (every rank passes all of them). A full
   * location splits them into one contiguous chunk per rank, and each rank
   * asks deal.II's Utilities::MPI::RemotePointEvaluation (unique mapping,
   * on the given, possibly moved, mapping) for its chunk; the owners of the
   * cells receive the global indices. An incremental update keeps every
   * point in its cell and only recomputes its reference coordinates (the
   * inverse of the mapping, locally on the owner); if any point has left
   * its cell on any rank, the update falls back to a full location.
   *
   * Points outside the mesh (e.g. inside a stent or the wall) are not
   * found; they are counted (n_outside()) and located() is false for them.
   * An incremental update does not look for them again; the next full
   * location does.
   */
  template <int dim>
  class ImmersedPointLocation
  {
  public:
    ImmersedPointLocation(const dealii::Triangulation<dim> &triangulation,
                          const MPI_Comm                    comm,
                          const double                      tolerance);

    /**
     * Locate @p points on @p mapping: incrementally if @p incremental and a
     * location exists, else (or if that fails) fully. Collective. Returns
     * true if a full location was made.
     */
    bool
    update(const std::vector<dealii::Point<dim>> &points,
           const dealii::Mapping<dim>            &mapping,
           const bool                             incremental);

    /// Local points of the active cell with index @p active_cell_index:
    /// entries [begin, end) of point_index() and reference_point().
    std::pair<unsigned int, unsigned int>
    cell_range(const unsigned int active_cell_index) const
    {
      return {cell_ptr[active_cell_index], cell_ptr[active_cell_index + 1]};
    }

    bool
    has_points(const unsigned int active_cell_index) const
    {
      return cell_ptr[active_cell_index] != cell_ptr[active_cell_index + 1];
    }

    /// The cells (active cell indices) with local points, in order.
    const std::vector<unsigned int> &
    cells() const
    {
      return cells_with_points;
    }

    const std::vector<unsigned int> &
    point_index() const
    {
      return local_index;
    }

    const std::vector<dealii::Point<dim>> &
    reference_point() const
    {
      return local_reference;
    }

    /// Replicated: whether point i was found (in some rank's cell).
    const std::vector<char> &
    located() const
    {
      return found;
    }

    unsigned int
    n_outside() const
    {
      return outside;
    }

    unsigned int
    n_full_locations() const
    {
      return full_locations;
    }

    unsigned int
    n_incremental_updates() const
    {
      return incremental_updates;
    }

  private:
    void
    locate_fully(const std::vector<dealii::Point<dim>> &points,
                 const dealii::Mapping<dim>            &mapping);

    /// false if some point left its cell (collective).
    bool
    update_reference_points(const std::vector<dealii::Point<dim>> &points,
                            const dealii::Mapping<dim>            &mapping);

    /// CRS arrays from (active cell index, point, reference point) triples.
    void
    build(
      std::vector<std::tuple<unsigned int, unsigned int, dealii::Point<dim>>>
        &entries);

    const dealii::Triangulation<dim> &triangulation;
    const MPI_Comm                    comm;
    const double                      tolerance;

    std::vector<unsigned int>       cell_ptr;
    std::vector<unsigned int>       cells_with_points;
    std::vector<unsigned int>       local_index;
    std::vector<dealii::Point<dim>> local_reference;
    std::vector<char>               found;
    unsigned int                    outside             = 0;
    unsigned int                    full_locations      = 0;
    unsigned int                    incremental_updates = 0;
    bool                            valid               = false;
  };
} // namespace valvefsi

#endif
