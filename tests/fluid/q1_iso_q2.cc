// FluidAssembler with Discretization::q1_on_subcells (Q1 iso Q2, the matrix
// of Fluid/Preconditioner matrix = Q1 iso Q2) against its definition: the
// Q1-Q1 VMS equations on the mesh refined once, with the stabilization of
// the Q2 cell, assembled by the native Q1 assembler on a second DoF
// handler. The refined cells' metric is G_sub = 4 G of the Q2 cell, so the
// Q1 side gets the parameters that give the same tau_M and tau_C: scaling
// s' = 2 s, C_t' = 4 C_t, C_I' = C_I / 4, C_c' = C_c / 4 (taubar has no
// parameter: the taubar term is off on both sides; its kernel is that of
// the native element). On a randomly distorted mesh, with
// random velocity, pressure, rate and mesh-velocity fields (the same nodal
// values on both), a body force and a variable tau_M scaling, in 2D and 3D,
// steady and transient: every matrix entry and residual entry must agree
// with the refined Q1 one to 1e-12 relative to the largest (rounding: about
// 1e-15), and the sparsity patterns must be the same (the sub-cell pattern
// of coupled_dof_groups() against DoFTools on the refined mesh). The Q2
// side uses MappingQ(2), the refined Q1 side MappingQ(1): on straight cells
// both describe the same geometry.

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <valvefsi/fluid/fluid_assembler.h>
#include <valvefsi/linear_algebra/trilinos_setup.h>

#include <iostream>
#include <random>

using namespace dealii;
using namespace valvefsi;

namespace
{
  /// The component and position of every DoF.
  template <int dim>
  std::vector<std::pair<unsigned int, Point<dim>>>
  dof_nodes(const Mapping<dim> &mapping, const DoFHandler<dim> &dofs)
  {
    const auto                                      &fe = dofs.get_fe();
    std::vector<std::pair<unsigned int, Point<dim>>> nodes(dofs.n_dofs());
    std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
    for (const auto &cell : dofs.active_cell_iterators())
      {
        cell->get_dof_indices(indices);
        for (unsigned int i = 0; i < indices.size(); ++i)
          nodes[indices[i]] = {fe.system_to_component_index(i).first,
                               mapping.transform_unit_to_real_cell(
                                 cell, fe.unit_support_point(i))};
      }
    return nodes;
  }

  struct Errors
  {
    double       matrix = 1e300, residual = 1e300;
    bool         same_pattern = false;
    unsigned int unmatched    = 0;
  };
} // namespace

template <int dim>
Errors
q1_iso_q2_errors(const bool steady)
{
  Triangulation<dim> coarse, fine;
  GridGenerator::subdivided_hyper_cube(coarse, dim == 2 ? 3 : 2, 0, 1);
  GridTools::distort_random(0.2, coarse, true, 7);
  fine.copy_triangulation(coarse);
  fine.refine_global(1);

  FluidParameters params;
  params.degree                     = 2;
  params.density                    = 1.3;
  params.viscosity                  = 0.05;
  params.body_force                 = dim == 2 ? "x*y; 1-x" : "x*y; 1-x; z";
  params.stabilization.C_I          = 96; // 6 k^4, the default
  params.stabilization.scaling      = "1 + x*x";
  params.stabilization.tau_bar_term = false;
  FluidParameters params_q1         = params;
  params_q1.degree                  = 1;
  params_q1.stabilization.C_I       = params.stabilization.C_I / 4;
  params_q1.stabilization.C_t       = params.stabilization.C_t * 4;
  params_q1.stabilization.C_c       = params.stabilization.C_c / 4;
  params_q1.stabilization.scaling   = "2 * (1 + x*x)";

  FESystem<dim>   fe2(FE_Q<dim>(2), dim, FE_Q<dim>(2), 1);
  FESystem<dim>   fe1(FE_Q<dim>(1), dim, FE_Q<dim>(1), 1);
  DoFHandler<dim> dofs2(coarse), dofs1(fine);
  dofs2.distribute_dofs(fe2);
  dofs1.distribute_dofs(fe1);
  MappingQ<dim> mapping2(2), mapping1(1);

  // Q2 DoF -> refined Q1 DoF at the same node in the same component
  const auto nodes2 = dof_nodes(mapping2, dofs2);
  const auto nodes1 = dof_nodes(mapping1, dofs1);
  Errors     errors;
  if (nodes1.size() != nodes2.size())
    return errors;
  std::vector<types::global_dof_index> to1(nodes2.size());
  for (unsigned int i = 0; i < nodes2.size(); ++i)
    {
      unsigned int best = 0;
      double       d    = 1e300;
      for (unsigned int j = 0; j < nodes1.size(); ++j)
        if (nodes1[j].first == nodes2[i].first &&
            nodes1[j].second.distance(nodes2[i].second) < d)
          {
            d    = nodes1[j].second.distance(nodes2[i].second);
            best = j;
          }
      to1[i] = best;
      errors.unmatched += d > 1e-12 ? 1 : 0;
    }

  ExpressionConstants                                               constants;
  std::map<types::boundary_id, const FluidBoundaryCondition<dim> *> bcs;
  using Assembler = FluidAssembler<dim>;
  Assembler iso(params,
                mapping2,
                dofs2,
                bcs,
                constants,
                Assembler::Discretization::q1_on_subcells);
  Assembler q1(params_q1, mapping1, dofs1, bcs, constants);

  const IndexSet            all2 = complete_index_set(dofs2.n_dofs());
  const IndexSet            all1 = complete_index_set(dofs1.n_dofs());
  AffineConstraints<double> none2(all2), none1(all1);
  none2.close();
  none1.close();
  const auto                     groups = iso.coupled_dof_groups();
  TrilinosWrappers::SparseMatrix A2, A1;
  reinit_distributed_matrix(
    A2, dofs2, none2, false, all2, all2, MPI_COMM_SELF, &groups);
  reinit_distributed_matrix(A1, dofs1, none1, false, all1, all1, MPI_COMM_SELF);
  errors.same_pattern = A2.n_nonzero_elements() == A1.n_nonzero_elements();

  std::array<TrilinosWrappers::MPI::Vector, 3> f2, f1;
  for (unsigned int k = 0; k < 3; ++k)
    {
      f2[k].reinit(all2, MPI_COMM_SELF);
      f1[k].reinit(all1, MPI_COMM_SELF);
      std::mt19937                           gen(11 + k);
      std::uniform_real_distribution<double> d(-1, 1);
      for (unsigned int i = 0; i < nodes2.size(); ++i)
        {
          f2[k][i]      = (k == 2 ? 0.3 : 1.0) * d(gen);
          f1[k][to1[i]] = f2[k][i];
        }
    }
  typename Assembler::Fields fields2, fields1;
  fields2.state         = &f2[0];
  fields2.rate          = steady ? nullptr : &f2[1];
  fields2.mesh_velocity = &f2[2];
  fields1.state         = &f1[0];
  fields1.rate          = steady ? nullptr : &f1[1];
  fields1.mesh_velocity = &f1[2];
  typename Assembler::Options options;
  options.cf   = steady ? 1.0 : 0.7;
  options.cm   = steady ? 0.0 : 13.0;
  options.dt   = steady ? 0.0 : 0.05;
  options.time = 0.3;
  TrilinosWrappers::MPI::Vector R2(all2, MPI_COMM_SELF),
    R1(all1, MPI_COMM_SELF);
  iso.assemble(fields2, options, none2, &A2, R2);
  q1.assemble(fields1, options, none1, &A1, R1);

  double diff = 0, size = 0;
  for (unsigned int i = 0; i < nodes2.size(); ++i)
    for (auto it = A2.begin(i); it != A2.end(i); ++it)
      {
        diff =
          std::max(diff,
                   std::abs(it->value() - A1.el(to1[i], to1[it->column()])));
        size = std::max(size, std::abs(it->value()));
      }
  errors.matrix = diff / size;
  diff = size = 0;
  for (unsigned int i = 0; i < nodes2.size(); ++i)
    {
      diff = std::max(diff, std::abs(R2[i] - R1[to1[i]]));
      size = std::max(size, std::abs(R1[to1[i]]));
    }
  errors.residual = diff / size;
  return errors;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool                             ok = true;
  for (const bool steady : {true, false})
    {
      const Errors e2   = q1_iso_q2_errors<2>(steady);
      const Errors e3   = q1_iso_q2_errors<3>(steady);
      const bool   pass = e2.unmatched == 0 && e3.unmatched == 0 &&
                        e2.same_pattern && e3.same_pattern &&
                        e2.matrix < 1e-12 && e3.matrix < 1e-12 &&
                        e2.residual < 1e-12 && e3.residual < 1e-12;
      ok = ok && pass;
      std::cout << (pass ? "PASS" : "FAIL") << " "
                << (steady ? "steady   " : "transient")
                << "  Q1 iso Q2 against Q1 refined: matrix 2D " << e2.matrix
                << " 3D " << e3.matrix << ", residual 2D " << e2.residual
                << " 3D " << e3.residual << " (tolerance 1e-12); same pattern "
                << (e2.same_pattern && e3.same_pattern ? "yes" : "no")
                << ", unmatched nodes " << e2.unmatched + e3.unmatched
                << std::endl;
    }
  return ok ? 0 : 1;
}
