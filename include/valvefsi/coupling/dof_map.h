#ifndef valvefsi_coupling_dof_map_h
#define valvefsi_coupling_dof_map_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>

#include <functional>
#include <utility>
#include <vector>

namespace valvefsi
{
  /**
   * The correspondence between the DoFs of two DoF handlers on the same
   * triangulation whose elements share a scalar base element, e.g. the
   * velocity components of the fluid's FE_Q(k)^dim x FE_Q(k) and the
   * components of the mesh displacement's FE_Q(k)^dim: DoF i of A and
   * DoF j of B are paired when they are the same local DoF (same shape
   * function of the same component) of the same cell. Both handlers may be
   * numbered in any way; no support points or geometry are involved.
   *
   * Which DoFs are paired:
   * - the DoFs of A in @p a_dofs (e.g. the locally owned or the locally
   *   relevant ones), each once (the first cell that has it),
   * - of the cells for which @p cell_filter is true (given A's cell; it
   *   must only accept cells that are not artificial),
   * - of the components c of A with component_map[c] a component of B
   *   (dealii::numbers::invalid_unsigned_int: not paired, e.g. the
   *   pressure),
   * - with @p with_coarser_neighbor_faces also the DoFs on the face of a
   *   coarser (not artificial) neighbour of an accepted cell: they are the
   *   masters of the cell's hanging DoFs on that face and move with it.
   *
   * The pairs are in the order of the cells and of the local DoFs, so they
   * are the same on every run with the same partition.
   */
  template <int dim>
  class DoFMap
  {
  public:
    using Pair       = std::pair<dealii::types::global_dof_index,
                           dealii::types::global_dof_index>;
    using CellFilter = std::function<bool(
      const typename dealii::DoFHandler<dim>::active_cell_iterator &)>;

    DoFMap(const dealii::DoFHandler<dim>   &a,
           const dealii::DoFHandler<dim>   &b,
           const std::vector<unsigned int> &component_map,
           const dealii::IndexSet          &a_dofs,
           const CellFilter                &cell_filter,
           const bool with_coarser_neighbor_faces = false);

    /// The pairs (DoF of A, DoF of B).
    const std::vector<Pair> &
    pairs() const
    {
      return dof_pairs;
    }

  private:
    std::vector<Pair> dof_pairs;
  };
} // namespace valvefsi

#endif
