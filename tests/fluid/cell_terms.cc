// Checks the extra-cell-terms slot of the fluid assembler
// (FluidAssembler::add_cell_terms, coupling/fluid_cell_terms.h) with a test
// term that adds int w.(g + c u) over the cells it acts on (a constant g and
// a coefficient c times the velocity at the residual's time level), on a
// randomly distorted mesh with random fields, Q1 and Q2, 2D and 3D:
//
// 1. Residual. With g = -rho f and c = 0 the term is the Galerkin part
//    -(w, rho f) of a body force f. The body force also enters the
//    momentum residual r_M inside the stabilization (u' = -tau_M r_M / rho),
//    so the two residuals agree only when the stabilization is scaled out:
//    Stabilization/Scaling s = 1e-14 (tau_M ~ 1e-15) and C_c = 1e30 (so
//    that tau_C = (C_c tau_M tr G)^(-1) stays small too). Then
//    ||R(term, f = 0) - R(no term, Fluid/Body force = f)|| / ||R|| must be
//    below 1e-12 (the terms left out are ~1e-14 relative).
//    Controls that the check can fail: the residual without the term, and
//    with the term acting on every other cell only (acts_on), must both
//    differ by more than 1e-3.
// 2. Tangent. With c = 10 (and the stabilization as usual, transient chain
//    factors cf = 0.7, cm = 13) the Jacobian with the term's tangent
//    c cf (w, N_b) must match central finite differences of the residual
//    (relative 1e-6, as in unit/fluid/tangent); the same term without its
//    tangent must fail that check (discrepancy above 1e-3).

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>

#include <valvefsi/coupling/fluid_cell_terms.h>
#include <valvefsi/fluid/fluid_assembler.h>

#include <iostream>
#include <random>

using namespace dealii;
using namespace valvefsi;

/// int w.(g + c u) on the cells with an even index (or on all cells).
template <int dim>
class TestTerm : public FluidCellTerms<dim>
{
public:
  Tensor<1, dim> g;
  double         c             = 0;
  bool           every_other   = false;
  bool           with_tangent  = true;
  mutable int    cells_visited = 0;

  bool
  acts_on(const typename Triangulation<dim>::active_cell_iterator &cell)
    const override
  {
    return !every_other || cell->active_cell_index() % 2 == 0;
  }

  void
  add_cell(const typename FluidCellTerms<dim>::Cell &cell,
           const bool                                with_matrix,
           std::vector<double>                      &R,
           std::vector<double>                      &K) const override
  {
    ++cells_visited;
    const FEValues<dim> &fv  = *cell.fe_values;
    const unsigned int   n_s = cell.n_s;
    const unsigned int   n_c = cell.n_c;
    AssertThrow(fv.get_cell()->active_cell_index() ==
                  cell.cell->active_cell_index(),
                ExcMessage("fe_values is not reinit'ed on the cell"));
    for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
      {
        Tensor<1, dim> u;
        for (unsigned int b = 0; b < n_s; ++b)
          for (unsigned int i = 0; i < dim; ++i)
            u[i] += (*cell.state)[b][i] * fv.shape_value(b, q);
        const Tensor<1, dim> value = g + c * u;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int a = 0; a < n_s; ++a)
            R[i * n_s + a] += fv.shape_value(a, q) * value[i] * fv.JxW(q);
        if (with_matrix && with_tangent)
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int b = 0; b < n_s; ++b)
              for (unsigned int a = 0; a < n_s; ++a)
                K[((i * n_c + i) * n_s + b) * n_s + a] +=
                  c * cell.cf * fv.shape_value(a, q) * fv.shape_value(b, q) *
                  fv.JxW(q);
      }
  }
};

template <int dim>
struct Problem
{
  explicit Problem(const unsigned int degree)
    : tria(MPI_COMM_WORLD)
    , fe(FE_Q<dim>(degree), dim, FE_Q<dim>(degree), 1)
    , dofs(tria)
    , mapping(degree)
  {
    Triangulation<dim> serial;
    GridGenerator::subdivided_hyper_cube(serial, dim == 2 ? 4 : 2, 0, 1, true);
    GridTools::distort_random(0.2, serial, true, 42);
    tria.copy_triangulation(serial);
    dofs.distribute_dofs(fe);
    owned    = dofs.locally_owned_dofs();
    relevant = DoFTools::extract_locally_relevant_dofs(dofs);
    DynamicSparsityPattern dsp(relevant);
    DoFTools::make_sparsity_pattern(dofs, dsp);
    SparsityTools::distribute_sparsity_pattern(dsp,
                                               owned,
                                               MPI_COMM_WORLD,
                                               relevant);
    J.reinit(owned, owned, dsp, MPI_COMM_WORLD);
    none.close();
    is_pressure.assign(dofs.n_dofs(), false);
    std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dofs.active_cell_iterators())
      if (!cell->is_artificial())
        {
          cell->get_dof_indices(cell_dofs);
          for (unsigned int i = 0; i < cell_dofs.size(); ++i)
            is_pressure[cell_dofs[i]] =
              fe.system_to_component_index(i).first == dim;
        }
  }

  TrilinosWrappers::MPI::Vector
  random_vector(const unsigned int seed, const double scale) const
  {
    TrilinosWrappers::MPI::Vector v(owned, MPI_COMM_WORLD);
    for (const auto i : owned)
      {
        std::mt19937                           gen(seed * 1000003u + i);
        std::uniform_real_distribution<double> d(-1, 1);
        v[i] = scale * d(gen);
      }
    v.compress(VectorOperation::insert);
    return v;
  }

  TrilinosWrappers::MPI::Vector
  ghosted(const TrilinosWrappers::MPI::Vector &v) const
  {
    TrilinosWrappers::MPI::Vector g(owned, relevant, MPI_COMM_WORLD);
    g = v;
    return g;
  }

  /// The residual at state + eps cf dir (rate + eps cm dir); the Jacobian
  /// into J if with_matrix.
  TrilinosWrappers::MPI::Vector
  residual(const FluidAssembler<dim>                   &assembler,
           const typename FluidAssembler<dim>::Options &options,
           const TrilinosWrappers::MPI::Vector         &state,
           const TrilinosWrappers::MPI::Vector         &rate,
           const TrilinosWrappers::MPI::Vector         &dir,
           const double                                 eps,
           const bool                                   with_matrix)
  {
    TrilinosWrappers::MPI::Vector s = state, r = rate;
    for (const auto i : owned)
      {
        s[i] += eps * (is_pressure[i] ? 1.0 : options.cf) * dir[i];
        r[i] += eps * (is_pressure[i] ? 0.0 : options.cm) * dir[i];
      }
    const auto                           sg = ghosted(s), rg = ghosted(r);
    typename FluidAssembler<dim>::Fields fields;
    fields.state = &sg;
    fields.rate  = options.dt > 0 ? &rg : nullptr;
    auto opt     = options;
    opt.matrix   = with_matrix;
    TrilinosWrappers::MPI::Vector R(owned, MPI_COMM_WORLD);
    assembler.assemble(fields, opt, none, with_matrix ? &J : nullptr, R);
    return R;
  }

  parallel::distributed::Triangulation<dim> tria;
  FESystem<dim>                             fe;
  DoFHandler<dim>                           dofs;
  MappingQ<dim>                             mapping;
  IndexSet                                  owned, relevant;
  TrilinosWrappers::SparseMatrix            J;
  AffineConstraints<double>                 none;
  std::vector<bool>                         is_pressure;
};

template <int dim>
FluidParameters
parameters(const unsigned int degree)
{
  FluidParameters params;
  params.degree            = degree;
  params.density           = 1.3;
  params.viscosity         = 0.05;
  params.stabilization.C_I = 6.0 * std::pow(degree, 4);
  params.body_force        = dim == 2 ? "0; 0" : "0; 0; 0";
  return params;
}

double
relative_difference(const TrilinosWrappers::MPI::Vector &a,
                    const TrilinosWrappers::MPI::Vector &b)
{
  auto d = a;
  d -= b;
  return d.l2_norm() / b.l2_norm();
}

/// Part 1: {term vs body force, no term, term on every other cell}.
template <int dim>
std::array<double, 3>
residual_check(const unsigned int degree)
{
  Problem<dim>        pb(degree);
  ExpressionConstants constants;
  const std::map<types::boundary_id, const FluidBoundaryCondition<dim> *> bcs;
  FluidParameters params       = parameters<dim>(degree);
  params.stabilization.scaling = "1e-14";
  params.stabilization.C_c     = 1e30;
  FluidParameters forced       = params;
  forced.body_force            = dim == 2 ? "0.7; -1.1" : "0.7; -1.1; 0.4";
  Tensor<1, dim> f;
  const double   f_values[] = {0.7, -1.1, 0.4};
  for (unsigned int i = 0; i < dim; ++i)
    f[i] = f_values[i];
  FluidAssembler<dim> with_force(forced, pb.mapping, pb.dofs, bcs, constants);
  FluidAssembler<dim> with_term(params, pb.mapping, pb.dofs, bcs, constants);
  FluidAssembler<dim> with_half(params, pb.mapping, pb.dofs, bcs, constants);
  FluidAssembler<dim> without(params, pb.mapping, pb.dofs, bcs, constants);
  TestTerm<dim>       term, half;
  term.g           = -params.density * f;
  half             = term;
  half.every_other = true;
  with_term.add_cell_terms(&term);
  with_half.add_cell_terms(&half);

  typename FluidAssembler<dim>::Options options; // steady
  const auto                            state = pb.random_vector(1, 1.0);
  const auto                            dir   = pb.random_vector(4, 1.0);
  const auto                            R_force =
    pb.residual(with_force, options, state, state, dir, 0.0, false);
  const auto R_term =
    pb.residual(with_term, options, state, state, dir, 0.0, false);
  const auto R_half =
    pb.residual(with_half, options, state, state, dir, 0.0, false);
  const auto R_none =
    pb.residual(without, options, state, state, dir, 0.0, false);
  AssertThrow(term.cells_visited ==
                static_cast<int>(pb.tria.n_locally_owned_active_cells()),
              ExcMessage("the term was not called on every cell"));
  return {{relative_difference(R_term, R_force),
           relative_difference(R_none, R_force),
           relative_difference(R_half, R_force)}};
}

/// Part 2: {tangent error with the term's tangent, without it}.
template <int dim>
std::array<double, 2>
tangent_check(const unsigned int degree)
{
  Problem<dim>        pb(degree);
  ExpressionConstants constants;
  const std::map<types::boundary_id, const FluidBoundaryCondition<dim> *> bcs;
  const FluidParameters params = parameters<dim>(degree);
  FluidAssembler<dim>   assembler(params, pb.mapping, pb.dofs, bcs, constants);
  TestTerm<dim>         term;
  term.g[0] = 0.3;
  term.c    = 10.0;
  assembler.add_cell_terms(&term);

  typename FluidAssembler<dim>::Options options;
  options.cf       = 0.7;
  options.cm       = 13.0;
  options.dt       = 0.05;
  const auto state = pb.random_vector(1, 1.0);
  const auto rate  = pb.random_vector(2, 2.0);
  const auto dir   = pb.random_vector(4, 1.0);

  std::array<double, 2> errors;
  for (const bool with_tangent : {true, false})
    {
      term.with_tangent = with_tangent;
      pb.residual(assembler, options, state, rate, dir, 0.0, true);
      TrilinosWrappers::MPI::Vector Jv(pb.owned, MPI_COMM_WORLD);
      pb.J.vmult(Jv, dir);
      const double eps = 1e-6;
      auto fd = pb.residual(assembler, options, state, rate, dir, eps, false);
      fd -= pb.residual(assembler, options, state, rate, dir, -eps, false);
      fd *= 1.0 / (2 * eps);
      errors[with_tangent ? 0 : 1] = relative_difference(fd, Jv);
    }
  return errors;
}

template <int dim>
bool
check(const unsigned int degree)
{
  const auto r = residual_check<dim>(degree);
  const auto t = tangent_check<dim>(degree);
  const bool pass =
    r[0] < 1e-12 && r[1] > 1e-3 && r[2] > 1e-3 && t[0] < 1e-6 && t[1] > 1e-3;
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << (pass ? "PASS" : "FAIL") << " " << dim << "D Q" << degree
              << "  residual: term vs body force " << r[0]
              << " (< 1e-12), no term " << r[1]
              << " (> 1e-3), every other cell " << r[2]
              << " (> 1e-3);  tangent: with term tangent " << t[0]
              << " (< 1e-6), without " << t[1] << " (> 1e-3)" << std::endl;
  return pass;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool                             ok = true;
  for (const unsigned int degree : {1u, 2u})
    {
      ok = check<2>(degree) && ok;
      ok = check<3>(degree) && ok;
    }
  return ok ? 0 : 1;
}
