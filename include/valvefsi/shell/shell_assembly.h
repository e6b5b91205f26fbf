#ifndef valvefsi_shell_shell_assembly_h
#define valvefsi_shell_shell_assembly_h

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <valvefsi/shell/shell_model.h>

#include <functional>
#include <vector>

namespace valvefsi
{
  namespace shell
  {
    /**
     * Element loops of the Kirchhoff-Love shell. Every function adds to
     * its output (callers zero it). Residual convention: R = f_int - f_ext,
     * tangent dR/du; loads add to f_ext and subtract their load stiffness
     * (times @p factor) from the tangent.
     *
     * The internal forces are the exact derivatives of the strain energy:
     * at each Gauss point the energy density is a function of the 15
     * numbers q = {x_u, x_v, x_uu, x_vv, x_uv}, differentiated twice by
     * forward automatic differentiation (Sacado), and chained to the
     * control points through the basis derivatives (q is linear in them).
     */
    double
    assemble_internal(const ShellModel             &model,
                      const ShellMaterial          &material,
                      const dealii::Vector<double> &u,
                      dealii::Vector<double>       &f_int,
                      dealii::SparseMatrix<double> *tangent,
                      const double                  factor = 1.0);

    /// The strain energy only (no derivatives).
    double
    strain_energy(const ShellModel             &model,
                  const ShellMaterial          &material,
                  const dealii::Vector<double> &u);

    /// Consistent mass matrix of the areal density @p rho_h.
    void
    assemble_mass(const ShellModel             &model,
                  const double                  rho_h,
                  dealii::SparseMatrix<double> &mass);

    /// Dead load per unit reference area, f(x) at the reference point.
    void
    add_surface_load(
      const ShellModel &model,
      const std::function<dealii::Tensor<1, 3>(const dealii::Point<3> &)> &f,
      const std::vector<bool> &patch_mask,
      dealii::Vector<double>  &f_ext);

    /**
     * Pressure p: a force p n per unit current area along the current
     * normal n = x_u x x_v / |x_u x x_v| (a follower load), or along the
     * reference normal per unit reference area (@p follower false).
     */
    void
    add_pressure(const ShellModel             &model,
                 const double                  p,
                 const bool                    follower,
                 const std::vector<bool>      &patch_mask,
                 const dealii::Vector<double> &u,
                 dealii::Vector<double>       &f_ext,
                 dealii::SparseMatrix<double> *tangent,
                 const double                  factor);

    /// Dead line load per unit reference length along edge points.
    void
    add_edge_load(
      const std::vector<ShellModel::EdgePoint> &points,
      const std::function<dealii::Tensor<1, 3>(const dealii::Point<3> &)> &f,
      dealii::Vector<double> &f_ext);

    /**
     * A bending moment @p m per unit reference length on an edge: the
     * potential -m phi, phi the rotation about the edge's reference tangent
     * of the vector x_n across the edge. phi is accumulated from the last
     * accepted state (@p t_old, @p phi_old per edge point), so that any
     * total rotation (several turns) is reached by steps below pi.
     */
    void
    add_edge_moment(const std::vector<ShellModel::EdgePoint> &points,
                    const std::vector<std::array<double, 3>> &t_old,
                    const std::vector<double>                &phi_old,
                    const double                              m,
                    const dealii::Vector<double>             &u,
                    dealii::Vector<double>                   &f_ext,
                    dealii::SparseMatrix<double>             *tangent,
                    const double                              factor);

    /// The vector across the edge and the accumulated angle at each edge
    /// point of the state @p u.
    void
    edge_rotation(const std::vector<ShellModel::EdgePoint> &points,
                  const std::vector<std::array<double, 3>> &t_old,
                  const std::vector<double>                &phi_old,
                  const dealii::Vector<double>             &u,
                  std::vector<std::array<double, 3>>       &t_new,
                  std::vector<double>                      &phi_new);
  } // namespace shell
} // namespace valvefsi

#endif
