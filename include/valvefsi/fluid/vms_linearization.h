#ifndef valvefsi_fluid_vms_linearization_h
#define valvefsi_fluid_vms_linearization_h

#include <valvefsi/fluid/vms_kernel.h>

#include <vector>

namespace valvefsi
{
  /**
   * What the derivative of the VMS residual needs at every quadrature
   * point of the locally owned fluid cells (VmsPointTangent), as the
   * matrix-free residual (MatrixFreeVms::add_cell_residual()) computed them,
   * with the kernel's coefficients: everything the exact Jacobian depends on,
   * so that MatrixFreeVms::vmult() applies the same derivative as the assembled
   * matrix. Entry active_cell_index * n_q + q; cells that were not
   * evaluated are flagged in fluid_cell.
   */
  template <int dim>
  struct VmsLinearization
  {
    VmsCoefficients                   coefficients;
    unsigned int                      n_q = 0;
    std::vector<VmsPointTangent<dim>> points;
    std::vector<bool>                 fluid_cell;
  };
} // namespace valvefsi

#endif
