// DoFMap between the fluid's FE_Q(2)^dim x FE_Q(2) and a displacement
// FE_Q(2)^dim on one locally refined mesh (hanging nodes), numbered
// differently (Cuthill-McKee / component-wise): every pair joins DoFs at
// the same support point and of the same component; with all cells every
// velocity DoF is paired once and no pressure DoF is; with a cell filter
// the pairs are the DoFs of the accepted cells, and with the coarser
// neighbours' faces also the masters of their hanging DoFs.

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>

#include <valvefsi/coupling/dof_map.h>

#include <algorithm>
#include <iostream>
#include <set>

namespace
{
  bool ok = true;

  void
  check(const std::string &what, const bool pass)
  {
    ok = ok && pass;
    std::cout << (pass ? "PASS " : "FAIL ") << what << std::endl;
  }

  template <int dim>
  void
  test()
  {
    std::cout << dim << "D" << std::endl;
    dealii::Triangulation<dim> tria;
    dealii::GridGenerator::hyper_cube(tria, 0, 1);
    tria.refine_global(dim == 2 ? 2 : 1);
    // refine the cell at the origin: its children have coarser neighbours;
    // they are the "wall" (material id 1)
    tria.begin_active()->set_refine_flag();
    tria.execute_coarsening_and_refinement();
    for (const auto &cell : tria.active_cell_iterators())
      cell->set_material_id(
        cell->level() + 1 == static_cast<int>(tria.n_levels()) ? 1 : 0);

    const dealii::FESystem<dim> fe_a(dealii::FE_Q<dim>(2),
                                     dim,
                                     dealii::FE_Q<dim>(2),
                                     1);
    const dealii::FESystem<dim> fe_b(dealii::FE_Q<dim>(2), dim);
    dealii::DoFHandler<dim>     a(tria), b(tria);
    a.distribute_dofs(fe_a);
    b.distribute_dofs(fe_b);
    dealii::DoFRenumbering::Cuthill_McKee(a);
    dealii::DoFRenumbering::component_wise(b);

    const dealii::MappingQ<dim>     mapping(1);
    std::vector<dealii::Point<dim>> xa(a.n_dofs()), xb(b.n_dofs());
    dealii::DoFTools::map_dofs_to_support_points(mapping, a, xa);
    dealii::DoFTools::map_dofs_to_support_points(mapping, b, xb);
    std::vector<unsigned int> ca(a.n_dofs()), cb(b.n_dofs());
    for (unsigned int c = 0; c <= dim; ++c)
      {
        for (const auto i : dealii::DoFTools::extract_dofs(
               a, fe_a.component_mask(dealii::FEValuesExtractors::Scalar(c))))
          ca[i] = c;
        if (c < dim)
          for (const auto i : dealii::DoFTools::extract_dofs(
                 b, fe_b.component_mask(dealii::FEValuesExtractors::Scalar(c))))
            cb[i] = c;
      }

    std::vector<unsigned int> components(dim + 1,
                                         dealii::numbers::invalid_unsigned_int);
    for (unsigned int d = 0; d < dim; ++d)
      components[d] = d;
    const auto same_place = [&](const auto &pairs) {
      for (const auto &p : pairs)
        if (xa[p.first].distance(xb[p.second]) > 1e-12 ||
            ca[p.first] != cb[p.second])
          return false;
      return true;
    };
    const auto first_dofs = [](const auto &pairs) {
      std::set<dealii::types::global_dof_index> s;
      for (const auto &p : pairs)
        s.insert(p.first);
      return s;
    };

    // all cells
    const dealii::IndexSet all = a.locally_owned_dofs();
    const auto             full =
      valvefsi::DoFMap<dim>(a, b, components, all, [](const auto &) {
        return true;
      }).pairs();
    check("all cells: same support point and component", same_place(full));
    check("all cells: every velocity DoF once",
          full.size() == dim * a.n_dofs() / (dim + 1) &&
            first_dofs(full).size() == full.size());
    std::set<dealii::types::global_dof_index> second;
    for (const auto &p : full)
      second.insert(p.second);
    check("all cells: a bijection onto B", second.size() == b.n_dofs());

    // the wall cells, without and with the coarser neighbours' faces
    const auto is_wall = [](const auto &cell) {
      return cell->material_id() == 1;
    };
    const auto wall_only =
      valvefsi::DoFMap<dim>(a, b, components, all, is_wall).pairs();
    const auto wall_faces =
      valvefsi::DoFMap<dim>(a, b, components, all, is_wall, true).pairs();
    check("wall cells: same support point and component",
          same_place(wall_only) && same_place(wall_faces));
    std::set<dealii::types::global_dof_index>    on_wall;
    std::vector<dealii::types::global_dof_index> local(fe_a.n_dofs_per_cell());
    for (const auto &cell : a.active_cell_iterators())
      if (is_wall(cell))
        {
          cell->get_dof_indices(local);
          for (unsigned int i = 0; i < local.size(); ++i)
            if (fe_a.system_to_component_index(i).first < dim)
              on_wall.insert(local[i]);
        }
    check("wall cells: exactly their velocity DoFs",
          first_dofs(wall_only) == on_wall);

    dealii::AffineConstraints<double> hanging;
    dealii::DoFTools::make_hanging_node_constraints(a, hanging);
    hanging.close();
    std::set<dealii::types::global_dof_index> masters;
    for (const auto i : on_wall)
      if (hanging.is_constrained(i))
        for (const auto &e : *hanging.get_constraint_entries(i))
          masters.insert(e.first);
    const auto with_faces = first_dofs(wall_faces);
    bool       covered    = !masters.empty();
    for (const auto m : masters)
      covered = covered && with_faces.count(m) == 1;
    check("with faces: the masters of the hanging DoFs are paired", covered);
    check("with faces: more than the wall cells' DoFs",
          with_faces.size() > on_wall.size() &&
            std::includes(with_faces.begin(),
                          with_faces.end(),
                          on_wall.begin(),
                          on_wall.end()));

    // a subset of A's DoFs
    dealii::IndexSet half(a.n_dofs());
    half.add_range(0, a.n_dofs() / 2);
    const auto part =
      valvefsi::DoFMap<dim>(a, b, components, half, [](const auto &) {
        return true;
      }).pairs();
    bool inside = !part.empty();
    for (const auto &p : part)
      inside = inside && half.is_element(p.first);
    check("restricted to a_dofs", inside && same_place(part));
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  test<2>();
  test<3>();
  std::cout << (ok ? "OK" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
