#ifndef valvefsi_fluid_vms_linearization_h
#define valvefsi_fluid_vms_linearization_h

#include <valvefsi/fluid/vms_kernel.h>

#include <vector>

namespace valvefsi
{
  /**
   * The point values and fluxes of the VMS residual at every quadrature
   * point of the locally owned fluid cells, as FluidAssembler::assemble()
   * computed them (Options::linearization), with the kernel's coefficients:
   * everything the exact Jacobian depends on, so that a matrix-free
   * evaluation (MatrixFreeJacobian) applies the same derivative as the
   * assembled matrix. Entry active_cell_index * n_q + q; cells that were
   * not assembled as fluid cells are flagged in fluid_cell.
   */
  template <int dim>
  struct VmsLinearization
  {
    VmsCoefficients                  coefficients;
    unsigned int                     n_q = 0;
    std::vector<VmsPointValues<dim>> values;
    std::vector<VmsPointFluxes<dim>> fluxes;
    std::vector<bool>                fluid_cell;
  };
} // namespace valvefsi

#endif
