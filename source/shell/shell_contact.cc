#include <deal.II/base/timer.h>

#include <valvefsi/shell/shell_contact.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace valvefsi
{
  namespace shell
  {
    ShellContact::ShellContact(const ShellModel &model,
                               const double      penalty,
                               const double      distance,
                               const double      search_factor)
      : model(model)
      , k_c(penalty)
      , r_c(distance)
      , search_distance(search_factor * distance)
      , forces(model.n_patches())
    {
      point_offset.push_back(0);
      for (const auto &e : model.elements())
        point_offset.push_back(point_offset.back() + e.points.size());
    }



    double
    ShellContact::project(const dealii::Point<3>       &x,
                          const unsigned int            e,
                          const dealii::Vector<double> &U,
                          std::array<double, 2>        &uv,
                          dealii::Point<3>             &xb,
                          std::array<double, 3>        &normal) const
    {
      const auto &el    = model.elements()[e];
      const auto &patch = model.patch(el.patch);
      const auto &lo = el.element.lower, &hi = el.element.upper;
      uv = {{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])}};
      ShapeValues          sv;
      dealii::Tensor<1, 3> xu, xv, xuu, xvv, xuv;
      for (unsigned int it = 0; it < 12; ++it)
        {
          patch.shape_values(el.element.span, uv[0], uv[1], sv);
          xb  = dealii::Point<3>();
          xu  = 0;
          xv  = 0;
          xuu = 0;
          xvv = 0;
          xuv = 0;
          for (unsigned int a = 0; a < sv.indices.size(); ++a)
            {
              const unsigned int   n = el.nodes[a];
              dealii::Tensor<1, 3> X = model.reference_position(n);
              for (unsigned int c = 0; c < 3; ++c)
                X[c] += U[3 * n + c];
              xb += sv.d[a][0] * X;
              xu += sv.d[a][1] * X;
              xv += sv.d[a][2] * X;
              xuu += sv.d[a][3] * X;
              xvv += sv.d[a][4] * X;
              xuv += sv.d[a][5] * X;
            }
          const dealii::Tensor<1, 3> r  = xb - x;
          const double               g0 = r * xu, g1 = r * xv;
          double H00 = xu * xu + r * xuu, H11 = xv * xv + r * xvv,
                 H01 = xu * xv + r * xuv;
          double det = H00 * H11 - H01 * H01;
          if (!(det > 0))
            {
              // fall back to the metric (Gauss-Newton)
              H00 = xu * xu;
              H11 = xv * xv;
              H01 = xu * xv;
              det = H00 * H11 - H01 * H01;
            }
          const double                du  = -(H11 * g0 - H01 * g1) / det;
          const double                dv  = -(-H01 * g0 + H00 * g1) / det;
          const std::array<double, 2> old = uv;
          uv[0] = std::min(std::max(uv[0] + du, lo[0]), hi[0]);
          uv[1] = std::min(std::max(uv[1] + dv, lo[1]), hi[1]);
          if (std::abs(uv[0] - old[0]) <= 1e-12 * (hi[0] - lo[0]) &&
              std::abs(uv[1] - old[1]) <= 1e-12 * (hi[1] - lo[1]))
            break;
        }
      patch.shape_values(el.element.span, uv[0], uv[1], sv);
      xb = dealii::Point<3>();
      xu = 0;
      xv = 0;
      for (unsigned int a = 0; a < sv.indices.size(); ++a)
        {
          const unsigned int   n = el.nodes[a];
          dealii::Tensor<1, 3> X = model.reference_position(n);
          for (unsigned int c = 0; c < 3; ++c)
            X[c] += U[3 * n + c];
          xb += sv.d[a][0] * X;
          xu += sv.d[a][1] * X;
          xv += sv.d[a][2] * X;
        }
      const auto nn = dealii::cross_product_3d(xu, xv);
      for (unsigned int c = 0; c < 3; ++c)
        normal[c] = nn[c] / nn.norm();
      return x.distance(xb);
    }



    void
    ShellContact::search(const dealii::Vector<double> &U)
    {
      dealii::Timer timer;
      pairs.clear();
      near.clear();
      smallest             = 1e300;
      active_count         = 0;
      const auto &elements = model.elements();
      // bounding boxes of the elements' current control points, grown by
      // the search distance, in a uniform grid of cells of the mean box size
      std::vector<std::array<double, 6>> box(elements.size());
      double                             mean = 0;
      for (unsigned int e = 0; e < elements.size(); ++e)
        {
          auto &b = box[e];
          b       = {{1e300, 1e300, 1e300, -1e300, -1e300, -1e300}};
          for (const unsigned int n : elements[e].nodes)
            for (unsigned int c = 0; c < 3; ++c)
              {
                const double x = model.reference_position(n)[c] + U[3 * n + c];
                b[c]           = std::min(b[c], x - search_distance);
                b[3 + c]       = std::max(b[3 + c], x + search_distance);
              }
          mean += std::max({b[3] - b[0], b[4] - b[1], b[5] - b[2]});
        }
      mean /= std::max<std::size_t>(1, elements.size());
      const double h   = mean;
      auto         key = [h](const double x, const double y, const double z) {
        const long i = static_cast<long>(std::floor(x / h)),
                   j = static_cast<long>(std::floor(y / h)),
                   k = static_cast<long>(std::floor(z / h));
        return (i * 73856093L) ^ (j * 19349663L) ^ (k * 83492791L);
      };
      std::unordered_map<long, std::vector<unsigned int>> grid;
      for (unsigned int e = 0; e < elements.size(); ++e)
        {
          const auto &b = box[e];
          for (double x = std::floor(b[0] / h) * h; x <= b[3]; x += h)
            for (double y = std::floor(b[1] / h) * h; y <= b[4]; y += h)
              for (double z = std::floor(b[2] / h) * h; z <= b[5]; z += h)
                grid[key(x + 0.5 * h, y + 0.5 * h, z + 0.5 * h)].push_back(e);
        }
      std::vector<std::pair<double, unsigned int>> candidate_list;
      for (unsigned int ea = 0; ea < elements.size(); ++ea)
        for (unsigned int qa = 0; qa < elements[ea].points.size(); ++qa)
          {
            const auto x =
              model.current_point(elements[ea], elements[ea].points[qa], U);
            const auto it = grid.find(key(x[0], x[1], x[2]));
            if (it == grid.end())
              continue;
            // the closest point on each other patch: candidates by the
            // distance to their control-point box (a lower bound of the
            // distance to the element, convex hull property), projected in
            // that order until the bound exceeds the best distance found
            candidate_list.clear();
            for (const unsigned int eb : it->second)
              {
                if (elements[eb].patch == elements[ea].patch)
                  continue;
                const auto &b = box[eb];
                if (x[0] < b[0] || x[0] > b[3] || x[1] < b[1] || x[1] > b[4] ||
                    x[2] < b[2] || x[2] > b[5])
                  continue;
                double dd = 0;
                for (unsigned int c = 0; c < 3; ++c)
                  {
                    const double lo = b[c] + search_distance,
                                 hi = b[3 + c] - search_distance;
                    const double g  = std::max({lo - x[c], 0.0, x[c] - hi});
                    dd += g * g;
                  }
                candidate_list.emplace_back(std::sqrt(dd), eb);
              }
            std::sort(candidate_list.begin(), candidate_list.end());
            std::map<unsigned int, Pair>   best;
            std::map<unsigned int, double> best_d;
            for (const auto &cand : candidate_list)
              {
                const unsigned int eb    = cand.second;
                const unsigned int patch = elements[eb].patch;
                const auto         bd    = best_d.find(patch);
                if (bd != best_d.end() && cand.first >= bd->second)
                  continue;
                std::array<double, 2> uv;
                std::array<double, 3> normal;
                dealii::Point<3>      xb;
                const double          d = project(x, eb, U, uv, xb, normal);
                if (bd != best_d.end() && d >= bd->second)
                  continue;
                double s = 0;
                for (unsigned int c = 0; c < 3; ++c)
                  s += (x[c] - xb[c]) * normal[c];
                // only orthogonal projections: a closest point on the free
                // boundary of B with the point beside the edge (not over the
                // surface) is no contact
                const double tangential =
                  std::sqrt(std::max(0.0, d * d - s * s));
                if (tangential > 0.25 * r_c)
                  continue;
                best[patch]   = Pair{ea, qa, eb, uv, normal, s, 0};
                best_d[patch] = d;
              }
            for (auto &b : best)
              {
                Pair      &p = b.second;
                const auto key_side =
                  std::make_pair(point_offset[ea] + qa, b.first);
                const auto side = sides.find(key_side);
                p.side          = side != sides.end() ? side->second :
                                                        (p.distance >= 0 ? 1 : -1);
                p.distance *= p.side;
                smallest = std::min(smallest, p.distance);
                near.push_back(p);
                if (p.distance < r_c)
                  {
                    pairs.push_back(p);
                    ++active_count;
                  }
              }
          }
      time_searching += timer.wall_time();
    }



    void
    ShellContact::add_sparsity(dealii::DynamicSparsityPattern &dsp) const
    {
      const auto                                  &elements = model.elements();
      std::vector<dealii::types::global_dof_index> dofs;
      for (const auto &p : pairs)
        {
          dofs.clear();
          for (const unsigned int e : {p.element_a, p.element_b})
            for (const unsigned int n : elements[e].nodes)
              for (unsigned int c = 0; c < 3; ++c)
                dofs.push_back(3 * n + c);
          std::sort(dofs.begin(), dofs.end());
          dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
          for (const auto i : dofs)
            dsp.add_entries(i, dofs.begin(), dofs.end(), true);
        }
    }



    void
    ShellContact::assemble(const dealii::Vector<double> &U,
                           dealii::Vector<double>       &residual,
                           dealii::SparseMatrix<double> *K,
                           const double                  factor)
    {
      const auto &elements = model.elements();
      for (auto &f : forces)
        f = 0;
      ShapeValues sv;
      for (const auto &p : pairs)
        {
          const auto &ea = elements[p.element_a];
          const auto &qa = ea.points[p.point_a];
          const auto &eb = elements[p.element_b];
          const auto  xa = model.current_point(ea, qa, U);
          model.patch(eb.patch).shape_values(eb.element.span,
                                             p.uv_b[0],
                                             p.uv_b[1],
                                             sv);
          dealii::Point<3> xb;
          for (unsigned int a = 0; a < eb.nodes.size(); ++a)
            for (unsigned int c = 0; c < 3; ++c)
              xb[c] += sv.d[a][0] * (model.reference_position(eb.nodes[a])[c] +
                                     U[3 * eb.nodes[a] + c]);
          double g = 0;
          for (unsigned int c = 0; c < 3; ++c)
            g += p.side * (xa[c] - xb[c]) * p.normal_b[c];
          if (g >= r_c)
            continue;
          // half weight: both designations are summed
          const double w = 0.5 * qa.weight * qa.reference.area;
          // potential k_c/(3 r_c) (r_c - g)^3: the force k_c (r_c - g)^2/r_c
          // starts smoothly at g = r_c (C1, no active-set chatter in Newton)
          const double f = k_c * (r_c - g) * (r_c - g) / r_c * w; // magnitude
          dealii::Tensor<1, 3> force; // on A, along s n_B
          for (unsigned int c = 0; c < 3; ++c)
            force[c] = f * p.side * p.normal_b[c];
          forces[ea.patch] += force;
          forces[eb.patch] -= force;
          for (unsigned int a = 0; a < ea.nodes.size(); ++a)
            for (unsigned int c = 0; c < 3; ++c)
              residual[3 * ea.nodes[a] + c] -= qa.d[a][0] * force[c];
          for (unsigned int b = 0; b < eb.nodes.size(); ++b)
            for (unsigned int c = 0; c < 3; ++c)
              residual[3 * eb.nodes[b] + c] += sv.d[b][0] * force[c];
          if (!K)
            continue;
          // d^2/dDelta^2 of the potential: 2 k_c (r_c - g)/r_c w n n^T
          std::vector<std::pair<unsigned int, double>> basis;
          for (unsigned int a = 0; a < ea.nodes.size(); ++a)
            basis.emplace_back(ea.nodes[a], qa.d[a][0]);
          for (unsigned int b = 0; b < eb.nodes.size(); ++b)
            basis.emplace_back(eb.nodes[b], -sv.d[b][0]);
          const double kw = factor * 2 * k_c * (r_c - g) / r_c * w;
          for (const auto &i : basis)
            for (const auto &j : basis)
              for (unsigned int c = 0; c < 3; ++c)
                for (unsigned int c2 = 0; c2 < 3; ++c2)
                  K->add(3 * i.first + c,
                         3 * j.first + c2,
                         kw * i.second * j.second * p.normal_b[c] *
                           p.normal_b[c2]);
        }
    }



    void
    ShellContact::accept(const dealii::Vector<double> &U)
    {
      search(U);
      // remember the side of every point within the search distance of
      // another patch in this accepted state; a point that leaves it
      // forgets its side (it is found again from an accepted state before
      // it can reach the other surface, as long as a step moves it less
      // than the search distance)
      const auto &elements = model.elements();
      std::map<std::pair<unsigned int, unsigned int>, int> kept;
      for (const auto &p : near)
        kept[std::make_pair(point_offset[p.element_a] + p.point_a,
                            elements[p.element_b].patch)] = p.side;
      sides.swap(kept);
    }
  } // namespace shell
} // namespace valvefsi
