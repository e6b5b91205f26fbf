// MatrixFreeVms (the VMS cell terms without a matrix) against the
// element loop of FluidAssembler, whose residual and assembled Jacobian are
// the references (its tangent is checked against finite differences in
// unit/fluid/tangent): on a randomly distorted mesh with one refined cell
// (hanging nodes), zero velocity on one boundary, random velocity,
// pressure, rate and mesh-velocity fields, a body force and a variable
// tau_M scaling, for Q1 and Q2 in 2D and 3D, steady and transient, the
// matrix-free residual R_mf (the assembler with Options::matrix_free) and
// the product J_mf x with its stored linearization for random x must meet
// ||R_mf - R|| / ||R|| and ||J_mf x - J x|| / ||J x|| below 1e-12
// (rounding: about 1e-15). The diagonal that MatrixFreeVms computes cell by
// cell (for the p-multigrid's smoother) must equal the assembled
// Jacobian's to 1e-12 relative (max norm) on the same mesh without the
// refined cell (at hanging nodes it is an approximation). Runs on any
// number of ranks (mpi/matrix-free-jacobian-np2 runs it on two).

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <valvefsi/fluid/fluid_assembler.h>
#include <valvefsi/fluid/matrix_free_vms.h>
#include <valvefsi/linear_algebra/trilinos_setup.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>

using namespace dealii;
using namespace valvefsi;

/// ||R_mf - R|| / ||R||, ||J_mf x - J x|| / ||J x|| and
/// max |diag_mf - diag J| / max |diag J|.
template <int dim>
std::array<double, 3>
matrix_free_error(const unsigned int degree,
                  const bool         steady,
                  const bool         hanging = true)
{
  Triangulation<dim> serial;
  GridGenerator::subdivided_hyper_cube(serial, dim == 2 ? 4 : 2, 0, 1, true);
  GridTools::distort_random(0.2, serial, true, 42);
  parallel::distributed::Triangulation<dim> tria(MPI_COMM_WORLD);
  tria.copy_triangulation(serial);
  for (const auto &cell : tria.active_cell_iterators())
    if (hanging && cell->is_locally_owned() && cell->center()[0] < 0.3 &&
        cell->center()[1] < 0.3)
      cell->set_refine_flag();
  tria.execute_coarsening_and_refinement();

  FluidParameters params;
  params.degree                = degree;
  params.density               = 1.3;
  params.viscosity             = 0.05;
  params.body_force            = dim == 2 ? "x*y; 1-x" : "x*y; 1-x; z";
  params.stabilization.C_I     = 6.0 * std::pow(degree, 4);
  params.stabilization.scaling = "1 + x*x";

  FESystem<dim>   fe(FE_Q<dim>(degree), dim, FE_Q<dim>(degree), 1);
  DoFHandler<dim> dofs(tria);
  dofs.distribute_dofs(fe);
  MappingQ<dim> mapping(degree);

  ExpressionConstants                                               constants;
  std::map<types::boundary_id, const FluidBoundaryCondition<dim> *> bcs;
  FluidAssembler<dim> assembler(params, mapping, dofs, bcs, constants);

  const IndexSet owned    = dofs.locally_owned_dofs();
  const IndexSet relevant = DoFTools::extract_locally_relevant_dofs(dofs);
  AffineConstraints<double> constraints(relevant);
  DoFTools::make_hanging_node_constraints(dofs, constraints);
  std::vector<bool> velocity_mask(dim + 1, true);
  velocity_mask[dim] = false;
  VectorTools::interpolate_boundary_values(mapping,
                                           dofs,
                                           0,
                                           Functions::ZeroFunction<dim>(dim +
                                                                        1),
                                           constraints,
                                           ComponentMask(velocity_mask));
  constraints.close();

  TrilinosWrappers::SparseMatrix J;
  reinit_distributed_matrix(
    J, dofs, constraints, false, owned, relevant, MPI_COMM_WORLD);

  const auto random_vector = [&](const unsigned int seed, const double scale) {
    TrilinosWrappers::MPI::Vector v(owned, MPI_COMM_WORLD);
    for (const auto i : owned)
      {
        std::mt19937                           gen(seed * 1000003u + i);
        std::uniform_real_distribution<double> d(-1, 1);
        v[i] = scale * d(gen);
      }
    v.compress(VectorOperation::insert);
    return v;
  };
  const auto ghosted = [&](const TrilinosWrappers::MPI::Vector &v) {
    TrilinosWrappers::MPI::Vector g(owned, relevant, MPI_COMM_WORLD);
    g = v;
    return g;
  };
  const auto state = ghosted(random_vector(1, 1.0));
  const auto rate  = ghosted(random_vector(2, 2.0));
  const auto mesh  = ghosted(random_vector(3, 0.3));
  const auto x     = random_vector(4, 1.0);

  typename FluidAssembler<dim>::Fields fields;
  fields.state         = &state;
  fields.rate          = steady ? nullptr : &rate;
  fields.mesh_velocity = &mesh;
  typename FluidAssembler<dim>::Options options;
  options.cf   = steady ? 1.0 : 0.7;
  options.cm   = steady ? 0.0 : 13.0;
  options.dt   = steady ? 0.0 : 0.05;
  options.time = 0.3;
  TrilinosWrappers::MPI::Vector R(owned, MPI_COMM_WORLD), R_mf(R);
  assembler.assemble(fields, options, constraints, &J, R);

  MatrixFreeVms<dim> mf;
  mf.reinit(mapping, dofs, constraints, degree + 1);
  options.matrix      = false;
  options.matrix_free = &mf;
  assembler.assemble(fields, options, constraints, nullptr, R_mf);
  mf.set_constrained_diagonal(J);
  R_mf -= R;
  TrilinosWrappers::MPI::Vector Jx(owned, MPI_COMM_WORLD), Mx(Jx);
  J.vmult(Jx, x);
  mf.vmult(Mx, x);
  Mx -= Jx;
  TrilinosWrappers::MPI::Vector diagonal(owned, MPI_COMM_WORLD);
  mf.compute_diagonal(diagonal);
  double max_diagonal = 0, max_difference = 0;
  for (const auto i : owned)
    {
      max_diagonal = std::max(max_diagonal, std::abs(J.diag_element(i)));
      max_difference =
        std::max(max_difference, std::abs(diagonal[i] - J.diag_element(i)));
    }
  max_diagonal   = Utilities::MPI::max(max_diagonal, MPI_COMM_WORLD);
  max_difference = Utilities::MPI::max(max_difference, MPI_COMM_WORLD);
  return {{R_mf.l2_norm() / R.l2_norm(),
           Mx.l2_norm() / Jx.l2_norm(),
           max_difference / max_diagonal}};
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool                             ok = true;
  for (const unsigned int degree : {1u, 2u})
    for (const bool steady : {true, false})
      {
        const auto e2   = matrix_free_error<2>(degree, steady);
        const auto e3   = matrix_free_error<3>(degree, steady);
        const auto d2   = matrix_free_error<2>(degree, steady, false);
        const auto d3   = matrix_free_error<3>(degree, steady, false);
        const bool pass = e2[0] < 1e-12 && e3[0] < 1e-12 && e2[1] < 1e-12 &&
                          e3[1] < 1e-12 && d2[2] < 1e-12 && d3[2] < 1e-12;
        ok = ok && pass;
        if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
          std::cout << (pass ? "PASS" : "FAIL") << " Q" << degree << " "
                    << (steady ? "steady   " : "transient")
                    << "  ||R_mf - R|| / ||R||  2D " << e2[0] << "  3D "
                    << e3[0] << "  ||J_mf x - J x|| / ||J x||  2D " << e2[1]
                    << "  3D " << e3[1] << "  diagonal 2D " << d2[2] << "  3D "
                    << d3[2] << "  (tolerance 1e-12)" << std::endl;
      }
  return ok ? 0 : 1;
}
