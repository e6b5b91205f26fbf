#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_accessor.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>
#include <deal.II/numerics/rtree.h>

#include <valvefsi/coupling/immersed_coupling.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace valvefsi
{
  namespace
  {
    // The first dim coordinates of a point of the 3D surface (the coupling
    // refuses dim != 3 when parsing; this only keeps the 2D instantiation
    // well-formed).
    template <int dim>
    dealii::Point<dim>
    to_point(const dealii::Point<3> &x)
    {
      dealii::Point<dim> p;
      for (unsigned int d = 0; d < dim; ++d)
        p[d] = x[d];
      return p;
    }
  } // namespace



  template <int dim>
  void
  ImmersedCoupling<dim>::update_surface(const dealii::Mapping<dim> *mapping)
  {
    const auto &fluid_mapping =
      mapping != nullptr ? *mapping : fluid->immersed_mapping();
    dealii::Timer timer;
    surface->immersed_points(points);
    const unsigned long sv = surface->immersed_version();
    const unsigned long mv = fluid->immersed_geometry_version();
    if (sv != surface_version || mv != mesh_version)
      {
        std::vector<dealii::Point<dim>> x(points.position.size());
        for (unsigned int i = 0; i < x.size(); ++i)
          x[i] = to_point<dim>(points.position[i]);
        location->update(x, fluid_mapping, params.incremental);
        // shape values of the local points
        const unsigned int n_s = scalar_fe->n_dofs_per_cell();
        const auto        &ref = location->reference_point();
        shape.resize(ref.size() * n_s);
        for (unsigned int j = 0; j < ref.size(); ++j)
          for (unsigned int a = 0; a < n_s; ++a)
            shape[j * n_s + a] = scalar_fe->shape_value(a, ref[j]);
        update_band(fluid_mapping);
        surface_version = sv;
        mesh_version    = mv;
      }
    // beta = tau_TAN (I - n x n) + tau_NOR n x n
    beta.resize(points.normal.size());
    const auto I = dealii::unit_symmetric_tensor<3>();
    for (unsigned int i = 0; i < beta.size(); ++i)
      {
        const auto nn = dealii::symmetrize(
          dealii::outer_product(points.normal[i], points.normal[i]));
        beta[i] =
          params.tangential_penalty * (I - nn) + params.normal_penalty * nn;
      }
    location_time += timer.wall_time();
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::update_band(const dealii::Mapping<dim> &mapping)
  {
    band.assign(context.triangulation.n_active_cells(), 1.0f);
    band_cells = 0;
    if (params.tau_m_scaling == 1.0 || points.position.empty())
      return;
    // The factor on tau_M is 1/sqrt(s_shell) within b = Band width cell
    // diameters of the nearest shell point and grows log-linearly to 1 at
    // 2 b: a cell that the moving mesh or shell carries across the edge of
    // the band changes its stabilization gradually (a jump of tau_M from
    // one step to the next excites spurious pressure modes).
    std::vector<dealii::Point<dim>> x(points.position.size());
    for (unsigned int i = 0; i < x.size(); ++i)
      x[i] = to_point<dim>(points.position[i]);
    const auto   tree     = dealii::pack_rtree(x);
    const double exponent = -0.5 * std::log(params.tau_m_scaling);
    for (const auto &cell : context.triangulation.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        const auto         vertices = mapping.get_vertices(cell);
        dealii::Point<dim> center;
        for (const auto &v : vertices)
          center += v;
        center /= vertices.size();
        double diameter = 0;
        for (const auto &v : vertices)
          diameter = std::max(diameter, 2 * center.distance(v));
        std::vector<dealii::Point<dim>> nearest;
        tree.query(boost::geometry::index::nearest(center, 1),
                   std::back_inserter(nearest));
        const double d =
          nearest[0].distance(center) / (params.band_width * diameter + 1e-300);
        if (d >= 2)
          continue;
        const double weight = std::min(1.0, 2.0 - d); // 1 inside the band
        band[cell->active_cell_index()] =
          static_cast<float>(std::exp(weight * exponent));
        if (d < 1)
          ++band_cells;
      }
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::fluid_velocity(
    const double                       w,
    std::vector<dealii::Tensor<1, 3>> &result) const
  {
    using Level                    = typename ImmersedFluid<dim>::Level;
    const auto            &dh      = fluid->immersed_dof_handler();
    const auto            &fe      = dh.get_fe();
    const auto            &old     = fluid->immersed_state(Level::old);
    const auto            &current = fluid->immersed_state(Level::iterate);
    const unsigned int     n_s     = scalar_fe->n_dofs_per_cell();
    const unsigned int     n       = points.position.size();
    std::vector<double>    values(3 * n, 0.0);
    dealii::Vector<double> u_old(fe.n_dofs_per_cell()),
      u_new(fe.n_dofs_per_cell());
    for (const auto &cell : dh.active_cell_iterators())
      {
        const unsigned int c = cell->active_cell_index();
        if (!cell->is_locally_owned() || !location->has_points(c))
          continue;
        cell->get_dof_values(old, u_old);
        cell->get_dof_values(current, u_new);
        const auto range = location->cell_range(c);
        for (unsigned int k = 0; k < fe.n_dofs_per_cell(); ++k)
          {
            const auto ca = fe.system_to_component_index(k);
            if (ca.first >= dim)
              continue;
            const double coefficient = u_old[k] + w * (u_new[k] - u_old[k]);
            for (unsigned int j = range.first; j < range.second; ++j)
              values[3 * location->point_index()[j] + ca.first] +=
                shape[j * n_s + ca.second] * coefficient;
          }
      }
    dealii::Utilities::MPI::sum(values, context.mpi_communicator, values);
    result.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int d = 0; d < 3; ++d)
        result[i][d] = values[3 * i + d];
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::update_load(const TimeStepInfo &step)
  {
    dealii::Timer timer;
    fluid_velocity(step.scheme.alpha_f, u1);
    const auto           &located = location->located();
    ImmersedSurface::Load load;
    const unsigned int    n = points.position.size();
    load.force.resize(n);
    load.stiffness.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      if (located[i])
        {
          // f = w (lambda n + beta (u_1 - u_2)) = force - stiffness u_2
          const double w = points.weight[i];
          load.force[i]  = w * (lambda[i] * points.normal[i] + beta[i] * u1[i]);
          load.stiffness[i] = w * beta[i];
        }
    surface->set_immersed_load(load);
    load_time += timer.wall_time();
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::measure_violation()
  {
    dealii::Timer timer;
    fluid_velocity(1.0, u1_new);
    const auto &located = location->located();
    double      sum = 0, area = 0;
    violation_max = 0;
    slip_flux     = 0;
    for (unsigned int i = 0; i < u1_new.size(); ++i)
      if (located[i])
        {
          const double slip =
            (u1_new[i] - points.new_velocity[i]) * points.normal[i];
          sum += points.weight[i] * slip * slip;
          slip_flux += points.weight[i] * slip;
          area += points.weight[i];
          violation_max = std::max(violation_max, std::abs(slip));
        }
    violation_rms = area > 0 ? std::sqrt(sum / area) : 0.0;
    load_time += timer.wall_time();
  }



  template <int dim>
  bool
  ImmersedCoupling<dim>::acts_on(
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell) const
  {
    return location->has_points(cell->active_cell_index());
  }



  template <int dim>
  double
  ImmersedCoupling<dim>::tau_m_scaling(
    const typename dealii::Triangulation<dim>::active_cell_iterator &cell) const
  {
    // tau_M = (s_shell (C_t / dt^2 + a.G a + C_I nu^2 G:G))^{-1/2} in the
    // band (update_band())
    return band[cell->active_cell_index()];
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::add_cell(
    const typename FluidCellTerms<dim>::Cell &cell,
    const bool                                with_matrix,
    std::vector<double>                      &R,
    std::vector<double>                      &K) const
  {
    const auto         start = std::chrono::steady_clock::now();
    const unsigned int n_s   = cell.n_s;
    const unsigned int n_c   = cell.n_c;
    Assert(n_s == scalar_fe->n_dofs_per_cell(), dealii::ExcInternalError());
    const auto  range = location->cell_range(cell.cell->active_cell_index());
    const auto &U     = *cell.state;
    for (unsigned int j = range.first; j < range.second; ++j)
      {
        const unsigned int i = location->point_index()[j];
        const double      *N = &shape[j * n_s];
        // u_1 at the point (t_{n+alpha_f})
        dealii::Tensor<1, 3> u;
        for (unsigned int a = 0; a < n_s; ++a)
          for (unsigned int c = 0; c < dim; ++c)
            u[c] += N[a] * U[a][c];
        const double               w = points.weight[i];
        const dealii::Tensor<1, 3> t = w * (lambda[i] * points.normal[i] +
                                            beta[i] * (u - points.velocity[i]));
        for (unsigned int c = 0; c < dim; ++c)
          for (unsigned int a = 0; a < n_s; ++a)
            R[c * n_s + a] += N[a] * t[c];
        if (!with_matrix)
          continue;
        for (unsigned int c = 0; c < dim; ++c)
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double k = w * beta[i][c][d] * cell.cf;
              if (k == 0)
                continue;
              for (unsigned int b = 0; b < n_s; ++b)
                {
                  double *Kcdb = &K[((c * n_c + d) * n_s + b) * n_s];
                  for (unsigned int a = 0; a < n_s; ++a)
                    Kcdb[a] += k * N[a] * N[b];
                }
            }
      }
    fluid_terms_time +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
  }



  template class ImmersedCoupling<2>;
  template class ImmersedCoupling<3>;
} // namespace valvefsi
