#ifndef valvefsi_coupling_immersed_fluid_h
#define valvefsi_coupling_immersed_fluid_h

#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

namespace valvefsi
{
  /**
   * What the fluid offers an immersed coupling: read access to its DoF
   * handler, its current (moved) mapping and its velocity at the time
   * levels of a step. The forcing itself goes into the fluid's assembler
   * through FluidCellTerms (coupling/fluid_cell_terms.h), which the fluid
   * takes from the components it finds in connect().
   */
  template <int dim>
  class ImmersedFluid
  {
  public:
    enum class Level
    {
      old,    ///< t_n (the last accepted state)
      iterate ///< t_{n+1}, the current iterate
    };

    virtual ~ImmersedFluid() = default;

    /// The velocity-pressure DoF handler (velocity components 0..dim-1).
    virtual const dealii::DoFHandler<dim> &
    immersed_dof_handler() const = 0;

    /// The configuration the fluid assembles on (a moving mesh: current).
    virtual const dealii::Mapping<dim> &
    immersed_mapping() const = 0;

    /// The undeformed configuration (usable from setup on; a moving mesh's
    /// current configuration only after its initialization).
    virtual const dealii::Mapping<dim> &
    immersed_reference_mapping() const = 0;

    /// Changes whenever the configuration changes.
    virtual unsigned long
    immersed_geometry_version() const = 0;

    /// Velocity and pressure at @p level (ghosted).
    virtual const dealii::TrilinosWrappers::MPI::Vector &
    immersed_state(const Level level) const = 0;

    /**
     * The sum over the cells of the extra cell terms' residual
     * contributions in the velocity components at the current iterate:
     * the total force the fluid's residual receives from the immersed
     * forcing (force balance check).
     */
    virtual dealii::Tensor<1, dim>
    immersed_force() const = 0;
  };
} // namespace valvefsi

#endif
