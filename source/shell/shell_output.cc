#include <deal.II/base/data_out_base.h>

#include <valvefsi/shell/shell_output.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace valvefsi
{
  namespace shell
  {
    ShellOutput::ShellOutput(const std::string &directory,
                             const std::string &basename)
      : directory(directory)
      , basename(basename)
    {}



    void
    ShellOutput::write(const ShellModel             &model,
                       const ShellMaterial          &material,
                       const dealii::Vector<double> &U,
                       const unsigned int            n_sub,
                       const unsigned int            index,
                       const double                  time,
                       const std::string            &suffix)
    {
      std::vector<dealii::DataOutBase::Patch<2, 3>> patches;
      const unsigned int n_data = 6; // u (3), MIPE top, bottom, patch
      ShapeValues        sv;
      const double       h = material.thickness;
      for (const auto &e : model.elements())
        {
          const auto                      &patch = model.patch(e.patch);
          const unsigned int               s     = n_sub > 0 ? n_sub :
                                                               std::max(patch.knots(0).degree(),
                                                      patch.knots(1).degree());
          dealii::DataOutBase::Patch<2, 3> p;
          p.n_subdivisions       = s;
          p.points_are_available = true;
          p.reference_cell       = dealii::ReferenceCells::Quadrilateral;
          p.data.reinit(n_data + 3, (s + 1) * (s + 1));
          for (unsigned int j = 0; j <= s; ++j)
            for (unsigned int i = 0; i <= s; ++i)
              {
                const double u =
                  e.element.lower[0] +
                  (e.element.upper[0] - e.element.lower[0]) * i / s;
                const double v =
                  e.element.lower[1] +
                  (e.element.upper[1] - e.element.lower[1]) * j / s;
                patch.shape_values(e.element.span, u, v, sv);
                std::array<double, 15> Q, q;
                Q.fill(0);
                double X[3] = {0, 0, 0}, d[3] = {0, 0, 0};
                for (unsigned int a = 0; a < sv.indices.size(); ++a)
                  {
                    const unsigned int node =
                      model.node(e.patch, sv.indices[a]);
                    const auto &P = model.reference_position(node);
                    for (unsigned int c = 0; c < 3; ++c)
                      {
                        X[c] += sv.d[a][0] * P[c];
                        d[c] += sv.d[a][0] * U[3 * node + c];
                        for (unsigned int b = 0; b < 5; ++b)
                          Q[3 * b + c] += sv.d[a][b + 1] * P[c];
                      }
                  }
                q = Q;
                for (unsigned int a = 0; a < sv.indices.size(); ++a)
                  {
                    const unsigned int node =
                      model.node(e.patch, sv.indices[a]);
                    for (unsigned int b = 0; b < 5; ++b)
                      for (unsigned int c = 0; c < 3; ++c)
                        q[3 * b + c] += sv.d[a][b + 1] * U[3 * node + c];
                  }
                ReferencePoint ref;
                ref.reinit(Q);
                const unsigned int k = i + j * (s + 1);
                for (unsigned int c = 0; c < 3; ++c)
                  p.data(c, k) = d[c];
                p.data(3, k) = max_principal_strain(ref, q, 0.5 * h);
                p.data(4, k) = max_principal_strain(ref, q, -0.5 * h);
                p.data(5, k) = e.patch;
                for (unsigned int c = 0; c < 3; ++c)
                  p.data(n_data + c, k) = X[c] + d[c];
                if ((i == 0 || i == s) && (j == 0 || j == s))
                  p.vertices[(i == s ? 1 : 0) + (j == s ? 2 : 0)] =
                    dealii::Point<3>(X[0] + d[0], X[1] + d[1], X[2] + d[2]);
              }
          p.patch_index = patches.size();
          patches.push_back(std::move(p));
        }
      const std::vector<std::string> names = {"displacement",
                                              "displacement",
                                              "displacement",
                                              "MIPE_top",
                                              "MIPE_bottom",
                                              "patch"};
      std::vector<std::tuple<
        unsigned int,
        unsigned int,
        std::string,
        dealii::DataComponentInterpretation::DataComponentInterpretation>>
                         ranges = {std::make_tuple(
          0,
          2,
          std::string("displacement"),
          dealii::DataComponentInterpretation::component_is_part_of_vector)};
      std::ostringstream name;
      name << basename << suffix << "-" << std::setw(5) << std::setfill('0')
           << index << ".vtu";
      {
        std::ofstream                 out(directory + "/" + name.str());
        dealii::DataOutBase::VtkFlags flags;
        flags.time = time;
        dealii::DataOutBase::write_vtu(patches, names, ranges, flags, out);
      }
      records.emplace_back(time, name.str());
      std::ofstream pvd(directory + "/" + basename + suffix + ".pvd");
      dealii::DataOutBase::write_pvd_record(pvd, records);
    }
  } // namespace shell
} // namespace valvefsi
