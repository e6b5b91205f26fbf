#include <deal.II/base/utilities.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/shell/shell_assembly.h>
#include <valvefsi/shell/shell_loads.h>

#include <cmath>

namespace valvefsi
{
  namespace shell
  {
    std::vector<std::string>
    split_items(const std::string &text, const bool also_commas)
    {
      std::vector<std::string> items;
      std::string              current;
      for (const char c : text + "|")
        if (c == '|' || (also_commas && c == ','))
          {
            const auto b = current.find_first_not_of(" \t");
            if (b != std::string::npos)
              items.push_back(
                current.substr(b, current.find_last_not_of(" \t") - b + 1));
            current.clear();
          }
        else
          current += c;
      return items;
    }



    std::pair<std::string, std::string>
    split_assignment(const std::string &item,
                     const std::string &section,
                     const std::string &entry)
    {
      const auto eq = item.find('=');
      check_input(eq != std::string::npos,
                  section,
                  entry,
                  "the item '" + item + "' needs the form 'where = what'.");
      auto trim = [](const std::string &s) {
        const auto b = s.find_first_not_of(" \t");
        return b == std::string::npos ?
                 std::string() :
                 s.substr(b, s.find_last_not_of(" \t") - b + 1);
      };
      return {trim(item.substr(0, eq)), trim(item.substr(eq + 1))};
    }



    Location
    parse_location(const std::string &text,
                   const ShellModel  &model,
                   const std::string &section,
                   const std::string &entry,
                   const bool         allow_point)
    {
      Location          loc;
      const auto        at    = text.find('@');
      const auto        colon = text.find(':');
      const std::string k =
        text.substr(0,
                    std::min(at, colon) == std::string::npos ?
                      text.size() :
                      std::min(at, colon));
      try
        {
          std::size_t pos = 0;
          const int   p   = std::stoi(k, &pos);
          if (pos != k.size() || p < 0)
            throw std::invalid_argument("");
          loc.patch = p;
        }
      catch (...)
        {
          throw InputError(section,
                           entry,
                           "'" + text +
                             "' does not start with a patch number (from 0).");
        }
      check_input(loc.patch < model.n_patches(),
                  section,
                  entry,
                  "'" + text + "' names patch " + std::to_string(loc.patch) +
                    ", but the shell has " + std::to_string(model.n_patches()) +
                    " patch(es).");
      const auto &patch = model.patch(loc.patch);
      if (at != std::string::npos && (colon == std::string::npos || at < colon))
        {
          check_input(allow_point,
                      section,
                      entry,
                      "'" + text +
                        "': a parametric point is not allowed here (use an "
                        "edge 'k:u0' or a corner 'k:u0v0').");
          const auto uv =
            dealii::Utilities::split_string_list(text.substr(at + 1));
          check_input(uv.size() == 2,
                      section,
                      entry,
                      "'" + text + "': a point is 'k@u,v'.");
          try
            {
              loc.u = std::stod(uv[0]);
              loc.v = std::stod(uv[1]);
            }
          catch (...)
            {
              throw InputError(section,
                               entry,
                               "'" + text + "': u and v must be numbers.");
            }
          check_input(
            loc.u >= patch.knots(0).front() && loc.u <= patch.knots(0).back() &&
              loc.v >= patch.knots(1).front() && loc.v <= patch.knots(1).back(),
            section,
            entry,
            "'" + text + "' lies outside the patch's parameter range.");
          loc.kind = Location::Kind::point;
          return loc;
        }
      check_input(colon != std::string::npos,
                  section,
                  entry,
                  "'" + text + "' is not 'k:edge', 'k:corner' or 'k@u,v'.");
      const std::string name = text.substr(colon + 1);
      try
        {
          if (name.size() == 2)
            {
              loc.kind = Location::Kind::edge;
              loc.edge = edge_from_string(name);
            }
          else if (name.size() == 4)
            {
              loc.kind  = Location::Kind::corner;
              loc.edge  = edge_from_string(name.substr(0, 2));
              loc.edge2 = edge_from_string(name.substr(2, 2));
              if (name[0] != 'u' || name[2] != 'v')
                throw std::invalid_argument("");
              loc.u = loc.edge == Edge::u0 ? patch.knots(0).front() :
                                             patch.knots(0).back();
              loc.v = loc.edge2 == Edge::v0 ? patch.knots(1).front() :
                                              patch.knots(1).back();
            }
          else
            throw std::invalid_argument("");
        }
      catch (...)
        {
          throw InputError(section,
                           entry,
                           "'" + name +
                             "' is neither an edge (u0, u1, v0, v1) nor a "
                             "corner (u0v0, u1v0, u0v1, u1v1).");
        }
      return loc;
    }



    std::vector<unsigned int>
    location_nodes(const ShellModel  &model,
                   const Location    &loc,
                   const unsigned int row)
    {
      if (loc.kind == Location::Kind::edge)
        return model.edge_nodes(loc.patch, loc.edge, row);
      const auto        &patch = model.patch(loc.patch);
      const unsigned int nu    = patch.n_control_points(0),
                         nv    = patch.n_control_points(1);
      const unsigned int i     = loc.edge == Edge::u0 ? 0 : nu - 1;
      const unsigned int j     = loc.edge2 == Edge::v0 ? 0 : nv - 1;
      return {model.node(loc.patch, patch.index(i, j))};
    }



    namespace
    {
      // "k:edge:xyz" -> location text and component mask
      std::pair<std::string, std::array<bool, 3>>
      split_components(const std::string &item,
                       const std::string &section,
                       const std::string &entry)
      {
        const auto c = item.rfind(':');
        const auto f = item.find(':');
        check_input(c != std::string::npos && c != f,
                    section,
                    entry,
                    "the item '" + item +
                      "' needs the form 'k:edge:components' (components "
                      "from x, y, z).");
        std::array<bool, 3> mask{{false, false, false}};
        const std::string   comps = item.substr(c + 1);
        check_input(!comps.empty(),
                    section,
                    entry,
                    "the item '" + item + "' names no component.");
        for (const char ch : comps)
          {
            check_input(ch == 'x' || ch == 'y' || ch == 'z',
                        section,
                        entry,
                        "'" + comps + "' is not a list of components x, y, z.");
            mask[ch - 'x'] = true;
          }
        return {item.substr(0, c), mask};
      }
    } // namespace



    ShellConstraints::ShellConstraints(const ShellParameters     &params,
                                       const ShellModel          &model,
                                       const ExpressionConstants &constants)
      : constrained(model.n_dofs(), false)
    {
      const std::string section = "Shell/Boundary conditions";
      for (const auto &item : split_items(params.pinned, true))
        {
          const auto loc =
            parse_location(item, model, section, "Pinned", false);
          for (const unsigned int n : location_nodes(model, loc))
            for (unsigned int c = 0; c < 3; ++c)
              add(3 * n + c, -1);
        }
      for (const auto &item : split_items(params.clamped, true))
        {
          const auto loc =
            parse_location(item, model, section, "Clamped", false);
          check_input(loc.kind == Location::Kind::edge,
                      section,
                      "Clamped",
                      "'" + item + "' is not an edge.");
          for (unsigned int row = 0; row < 2; ++row)
            for (const unsigned int n : location_nodes(model, loc, row))
              for (unsigned int c = 0; c < 3; ++c)
                add(3 * n + c, -1);
        }
      std::vector<std::array<unsigned int, 3>>
        symmetry_rows; // row1, row0, axis
      for (const auto &item : split_items(params.symmetry, true))
        {
          const auto loc =
            parse_location(item, model, section, "Symmetry", false);
          check_input(loc.kind == Location::Kind::edge,
                      section,
                      "Symmetry",
                      "'" + item + "' is not an edge.");
          const auto           row0 = location_nodes(model, loc, 0);
          const auto           row1 = location_nodes(model, loc, 1);
          dealii::Tensor<1, 3> across;
          for (unsigned int i = 0; i < row0.size(); ++i)
            across += model.reference_position(row1[i]) -
                      model.reference_position(row0[i]);
          unsigned int axis = 0;
          for (unsigned int c = 1; c < 3; ++c)
            if (std::abs(across[c]) > std::abs(across[axis]))
              axis = c;
          for (unsigned int i = 0; i < row0.size(); ++i)
            {
              // the edge lies in the plane x_axis = const, and the control
              // net crosses it at right angles
              check_input(std::abs(model.reference_position(row0[i])[axis] -
                                   model.reference_position(row0[0])[axis]) <=
                            1e-8 * across.norm(),
                          section,
                          "Symmetry",
                          "the edge '" + item +
                            "' does not lie in a coordinate plane.");
              const auto d = model.reference_position(row1[i]) -
                             model.reference_position(row0[i]);
              check_input(std::abs(d[axis]) >= (1 - 1e-8) * d.norm(),
                          section,
                          "Symmetry",
                          "the control net at the edge '" + item +
                            "' does not cross the plane of symmetry at "
                            "right angles.");
              symmetry_rows.push_back({{row1[i], row0[i], axis}});
              add(3 * row0[i] + axis, -1);
            }
        }
      for (const auto &item : split_items(params.fixed_components, true))
        {
          const auto lc = split_components(item, section, "Fixed components");
          const auto loc =
            parse_location(lc.first, model, section, "Fixed components", false);
          for (const unsigned int n : location_nodes(model, loc))
            for (unsigned int c = 0; c < 3; ++c)
              if (lc.second[c])
                add(3 * n + c, -1);
        }
      for (const auto &item : split_items(params.prescribed, false))
        {
          const auto as =
            split_assignment(item, section, "Prescribed displacement");
          const auto lc =
            split_components(as.first, section, "Prescribed displacement");
          const auto loc = parse_location(
            lc.first, model, section, "Prescribed displacement", false);
          expressions.push_back(std::make_unique<Expression<3>>(
            as.second, 1, constants, section, "Prescribed displacement"));
          for (const unsigned int n : location_nodes(model, loc))
            for (unsigned int c = 0; c < 3; ++c)
              if (lc.second[c])
                add(3 * n + c, expressions.size() - 1);
        }
      // ties after all fixed DoFs: a DoF is tied at most once (the ties
      // of two symmetry edges at a corner are consistent)
      std::vector<bool> tied(constrained.size(), false);
      for (const auto &r : symmetry_rows)
        for (unsigned int c = 0; c < 3; ++c)
          if (c != r[2])
            {
              const unsigned int s = 3 * r[0] + c, m = 3 * r[1] + c;
              if (constrained[s] || tied[s] || s == m)
                continue;
              tied[s] = true;
              ties.push_back(Tie{s, {{m, 1.0}}});
            }
      // smooth joints of merged patches: where the edge rows of two patches
      // share their nodes, the next rows on both sides stay on one line
      // with the edge row (the tangent across the joint is continuous), by
      // u_B1 = (1 + r) u_0 - r u_A1, r = |X_B1 - X_0| / |X_A1 - X_0|
      if (params.merge_tolerance > 0 && params.smooth_joints)
        {
          for (unsigned int k = 0; k < model.n_patches(); ++k)
            for (const Edge e : {Edge::u0, Edge::u1, Edge::v0, Edge::v1})
              {
                const auto row0 = model.edge_nodes(k, e, 0);
                const auto row1 = model.edge_nodes(k, e, 1);
                // an edge shared with an earlier patch's edge?
                for (unsigned int k2 = 0; k2 < k; ++k2)
                  for (const Edge e2 : {Edge::u0, Edge::u1, Edge::v0, Edge::v1})
                    {
                      const auto other0 = model.edge_nodes(k2, e2, 0);
                      if (other0.size() != row0.size())
                        continue;
                      std::map<unsigned int, unsigned int> index;
                      for (unsigned int i = 0; i < other0.size(); ++i)
                        index[other0[i]] = i;
                      bool same = true;
                      for (const unsigned int n : row0)
                        same = same && index.count(n) > 0;
                      if (!same)
                        continue;
                      const auto other1 = model.edge_nodes(k2, e2, 1);
                      for (unsigned int i = 0; i < row0.size(); ++i)
                        {
                          const unsigned int n0 = row0[i], b1 = row1[i],
                                             a1 = other1[index[n0]];
                          const auto  &X0       = model.reference_position(n0);
                          const auto   da = model.reference_position(a1) - X0;
                          const auto   db = model.reference_position(b1) - X0;
                          const double r  = db.norm() / da.norm();
                          check_input((db + r * da).norm() <=
                                        1e-8 * (da.norm() + db.norm()),
                                      "Shell/Geometry",
                                      "Patch joints",
                                      "the control nets of patches " +
                                        std::to_string(k2) + " and " +
                                        std::to_string(k) +
                                        " do not cross their common edge in "
                                        "straight lines, so the joint cannot "
                                        "be smooth (use 'hinge').");
                          for (unsigned int c = 0; c < 3; ++c)
                            {
                              const unsigned int sd = 3 * b1 + c;
                              if (constrained[sd] || tied[sd])
                                continue;
                              tied[sd] = true;
                              ties.push_back(
                                Tie{sd,
                                    {{3 * n0 + c, 1 + r}, {3 * a1 + c, -r}}});
                            }
                        }
                    }
              }
        }
      for (const auto &t : ties)
        constrained[t.slave] = true;
    }



    void
    ShellConstraints::make_increment_constraints(
      const double                       t,
      const double                       factor,
      const dealii::Vector<double>      &u,
      const bool                         homogeneous,
      dealii::AffineConstraints<double> &cm) const
    {
      cm.clear();
      const auto v = values(t, factor);
      for (const auto &d : v)
        {
          cm.add_line(d.first);
          if (!homogeneous)
            cm.set_inhomogeneity(d.first, d.second - u[d.first]);
        }
      for (const auto &tie : ties)
        {
          cm.add_line(tie.slave);
          double target = 0;
          for (const auto &m : tie.masters)
            {
              cm.add_entry(tie.slave, m.first, m.second);
              target += m.second * u[m.first];
            }
          if (!homogeneous)
            cm.set_inhomogeneity(tie.slave, target - u[tie.slave]);
        }
      cm.close();
    }



    void
    ShellConstraints::add(const unsigned int dof, const int expression)
    {
      constrained[dof] = true;
      // a prescribed value wins over a zero constraint
      auto it = dof_expression.find(dof);
      if (it == dof_expression.end() || expression >= 0)
        dof_expression[dof] = expression;
    }



    std::map<dealii::types::global_dof_index, double>
    ShellConstraints::values(const double t, const double factor) const
    {
      std::vector<double> e(expressions.size());
      for (unsigned int k = 0; k < expressions.size(); ++k)
        {
          expressions[k]->function().set_time(t);
          e[k] = expressions[k]->function().value(dealii::Point<3>());
        }
      std::map<dealii::types::global_dof_index, double> v;
      for (const auto &d : dof_expression)
        v[d.first] = d.second < 0 ? 0.0 : factor * e[d.second];
      return v;
    }



    unsigned int
    ShellConstraints::n_constrained() const
    {
      return dof_expression.size() + ties.size();
    }



    ShellLoads::ShellLoads(const ShellParameters     &params,
                           const ShellModel          &model,
                           const ExpressionConstants &constants)
      : model(model)
      , rho_h(params.material.density * params.material.thickness)
      , follower(params.follower)
    {
      const std::string section = "Shell/Loads";
      surface                   = std::make_unique<Expression<3>>(
        params.surface_load, 3, constants, section, "Surface load");
      gravity = std::make_unique<Expression<3>>(
        params.gravity, 3, constants, section, "Gravity");
      pressure = std::make_unique<Expression<3>>(
        params.pressure, 1, constants, section, "Pressure");
      pressure_mask.assign(model.n_patches(), params.pressure_patches == "all");
      if (params.pressure_patches != "all")
        for (const auto &s : split_items(params.pressure_patches, true))
          {
            int k = -1;
            try
              {
                k = std::stoi(s);
              }
            catch (...)
              {}
            check_input(k >= 0 && k < static_cast<int>(model.n_patches()),
                        section,
                        "Pressure patches",
                        "'" + s + "' is not a patch number (0 to " +
                          std::to_string(model.n_patches() - 1) + ").");
            pressure_mask[k] = true;
          }
      for (const auto &item : split_items(params.point_loads, false))
        {
          const auto as = split_assignment(item, section, "Point loads");
          const auto loc =
            parse_location(as.first, model, section, "Point loads", true);
          check_input(loc.kind != Location::Kind::edge,
                      section,
                      "Point loads",
                      "'" + as.first + "' is an edge, not a point.");
          point_loads.push_back(
            PointLoad{loc.patch,
                      loc.u,
                      loc.v,
                      std::make_unique<Expression<3>>(
                        as.second, 3, constants, section, "Point loads")});
        }
      for (const auto &item : split_items(params.edge_loads, false))
        {
          const auto as = split_assignment(item, section, "Edge loads");
          const auto loc =
            parse_location(as.first, model, section, "Edge loads", false);
          check_input(loc.kind == Location::Kind::edge,
                      section,
                      "Edge loads",
                      "'" + as.first + "' is not an edge.");
          edge_loads.push_back(
            EdgeLoad{model.edge_points(loc.patch, loc.edge),
                     std::make_unique<Expression<3>>(
                       as.second, 3, constants, section, "Edge loads")});
        }
      for (const auto &item : split_items(params.edge_moments, false))
        {
          const auto as = split_assignment(item, section, "Edge moments");
          const auto loc =
            parse_location(as.first, model, section, "Edge moments", false);
          check_input(loc.kind == Location::Kind::edge,
                      section,
                      "Edge moments",
                      "'" + as.first + "' is not an edge.");
          EdgeMoment m;
          m.points = model.edge_points(loc.patch, loc.edge);
          m.m      = std::make_unique<Expression<3>>(
            as.second, 1, constants, section, "Edge moments");
          for (const auto &p : m.points)
            m.t_reference.push_back(p.across_vector);
          m.t_old = m.t_reference;
          m.phi_zero.assign(m.points.size(), 0.0);
          m.phi_old = m.phi_zero;
          edge_moments.push_back(std::move(m));
        }
    }



    void
    ShellLoads::assemble(const double                  t,
                         const double                  factor,
                         const dealii::Vector<double> &u,
                         const bool                    linear,
                         dealii::Vector<double>       &f_ext,
                         dealii::SparseMatrix<double> *K,
                         const double                  k_factor)
    {
      // dead surface load and gravity
      if (!surface->is_zero() || !gravity->is_zero())
        {
          surface->function().set_time(t);
          gravity->function().set_time(t);
          dealii::Vector<double> g(3);
          gravity->function().vector_value(dealii::Point<3>(), g);
          const std::vector<bool> all(model.n_patches(), true);
          add_surface_load(
            model,
            [&](const dealii::Point<3> &x) {
              dealii::Vector<double> s(3);
              surface->function().vector_value(x, s);
              dealii::Tensor<1, 3> f;
              for (unsigned int c = 0; c < 3; ++c)
                f[c] = factor * (s[c] + rho_h * g[c]);
              return f;
            },
            all,
            f_ext);
        }
      if (!pressure->is_zero())
        {
          pressure->function().set_time(t);
          const double p =
            factor * pressure->function().value(dealii::Point<3>());
          add_pressure(model,
                       p,
                       follower && !linear,
                       pressure_mask,
                       u,
                       f_ext,
                       K,
                       k_factor);
        }
      for (auto &pl : point_loads)
        {
          pl.f->function().set_time(t);
          dealii::Vector<double> f(3);
          pl.f->function().vector_value(dealii::Point<3>(), f);
          ShapeValues sv;
          model.patch(pl.patch).shape_values(pl.u, pl.v, sv);
          for (unsigned int a = 0; a < sv.indices.size(); ++a)
            for (unsigned int c = 0; c < 3; ++c)
              f_ext[3 * model.node(pl.patch, sv.indices[a]) + c] +=
                factor * sv.d[a][0] * f[c];
        }
      for (auto &el : edge_loads)
        {
          el.f->function().set_time(t);
          add_edge_load(
            el.points,
            [&](const dealii::Point<3> &x) {
              dealii::Vector<double> f(3);
              el.f->function().vector_value(x, f);
              dealii::Tensor<1, 3> r;
              for (unsigned int c = 0; c < 3; ++c)
                r[c] = factor * f[c];
              return r;
            },
            f_ext);
        }
      for (auto &em : edge_moments)
        {
          em.m->function().set_time(t);
          const double m = factor * em.m->function().value(dealii::Point<3>());
          if (linear)
            {
              const dealii::Vector<double> zero(u.size());
              add_edge_moment(em.points,
                              em.t_reference,
                              em.phi_zero,
                              m,
                              zero,
                              f_ext,
                              nullptr,
                              0);
            }
          else
            add_edge_moment(
              em.points, em.t_old, em.phi_old, m, u, f_ext, K, k_factor);
        }
    }



    void
    ShellLoads::accept(const dealii::Vector<double> &u)
    {
      for (auto &em : edge_moments)
        {
          std::vector<std::array<double, 3>> t;
          std::vector<double>                phi;
          edge_rotation(em.points, em.t_old, em.phi_old, u, t, phi);
          em.t_old   = t;
          em.phi_old = phi;
        }
    }
  } // namespace shell
} // namespace valvefsi
