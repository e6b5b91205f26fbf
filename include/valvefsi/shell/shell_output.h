#ifndef valvefsi_shell_shell_output_h
#define valvefsi_shell_shell_output_h

#include <deal.II/lac/vector.h>

#include <valvefsi/shell/kirchhoff_love.h>
#include <valvefsi/shell/shell_model.h>

#include <string>
#include <utility>
#include <vector>

namespace valvefsi
{
  namespace shell
  {
    /**
     * VTU output of the deformed midsurface: every Bezier element sampled
     * on @p subdivisions x @p subdivisions cells, with the displacement and
     * the maximum in-plane principal Green-Lagrange strain on both faces
     * (MIPE_top at xi3 = +h/2 along the normal x_u x x_v, MIPE_bottom at
     * -h/2), the patch number, and a PVD time series.
     */
    class ShellOutput
    {
    public:
      ShellOutput(const std::string &directory, const std::string &basename);

      void
      write(const ShellModel             &model,
            const ShellMaterial          &material,
            const dealii::Vector<double> &u,
            const unsigned int            subdivisions,
            const unsigned int            index,
            const double                  time,
            const std::string            &suffix);

    private:
      std::string                                 directory, basename;
      std::vector<std::pair<double, std::string>> records;
    };
  } // namespace shell
} // namespace valvefsi

#endif
