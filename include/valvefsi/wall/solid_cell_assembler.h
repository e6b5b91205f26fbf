#ifndef valvefsi_wall_solid_cell_assembler_h
#define valvefsi_wall_solid_cell_assembler_h

#include <deal.II/base/function.h>
#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe_values.h>

#include <valvefsi/coupling/conforming_wall.h>
#include <valvefsi/wall/solid_material.h>

#include <array>
#include <vector>

namespace valvefsi
{
  /**
   * Element residual and Jacobian of total-Lagrangian elastodynamics with
   * mass-proportional damping (Hsu et al. 2015, Eq. (40)):
   *
   *   R_{i,a} = int_Omega0 rho N_a (a_i + c v_i - f_i)
   *             + (F S)_{iK} dN_a/dX_K  dX,
   *
   * with F = I + Grad d, S = S(F^T F) of the material. The displacement d,
   * velocity v and acceleration a at the quadrature points come from the
   * per-shape-function coefficients the caller passes (their time levels
   * are the caller's business); the Jacobian is the derivative with respect
   * to one unknown field x with d d/dx = cd, d v/dx = cv, d a/dx = ca
   * (static: x = d, cd = 1; dynamic with displacement unknown or velocity
   * unknown: see SolidSolver and the conforming FSI).
   *
   * Works on a scalar FE_Q: the caller's FEValues are of the scalar element
   * on the reference configuration, and the results go into block storage
   * R[i n_s + a], K[((i n_c + j) n_s + b) n_s + a] with a component stride
   * n_c >= dim (the fluid's layout has n_c = dim + 1).
   */
  template <int dim>
  class SolidCellAssembler : public ConformingRegionKernel<dim>
  {
  public:
    using Factors    = typename ConformingRegionKernel<dim>::Factors;
    using CellFields = typename ConformingRegionKernel<dim>::CellFields;

    SolidCellAssembler(const SolidMaterial<dim>    &material,
                       const double                 density,
                       const double                 damping,
                       const dealii::Function<dim> *body_force);

    /**
     * Add the cell's contributions to @p R and (with @p with_matrix) to
     * @p K; @p fe_values must be reinit'ed on the cell with values,
     * gradients, JxW and (with a body force) quadrature points.
     */
    void
    add_cell(const dealii::FEValues<dim> &fe_values,
             const CellFields            &fields,
             const Factors               &factors,
             const unsigned int           n_c,
             const bool                   with_matrix,
             std::vector<double>         &R,
             std::vector<double>         &K) const override;

    /// Stored energy and kinetic energy of the cell.
    std::pair<double, double>
    cell_energies(const dealii::FEValues<dim> &fe_values,
                  const CellFields            &fields) const;

  private:
    const SolidMaterial<dim>    &material;
    const double                 density;
    const double                 damping;
    const dealii::Function<dim> *body_force;
  };
} // namespace valvefsi

#endif
