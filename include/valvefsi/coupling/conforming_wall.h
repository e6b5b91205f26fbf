#ifndef valvefsi_coupling_conforming_wall_h
#define valvefsi_coupling_conforming_wall_h

#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/coupling/wall_boundary_data.h>

#include <array>
#include <vector>

namespace valvefsi
{
  /**
   * The element kernel of a solid region that shares the fluid's mesh and
   * velocity unknowns (conforming FSI): the wall implements it
   * (SolidCellAssembler), the fluid's assembler calls it on the wall cells.
   *
   * The displacement d, velocity v and acceleration a at the quadrature
   * points come from per-shape-function coefficients (their time levels are
   * the caller's business); the Jacobian is the derivative with respect to
   * one unknown field x with d d/dx = cd, d v/dx = cv, d a/dx = ca. Results
   * go into block storage R[i n_s + a], K[((i n_c + j) n_s + b) n_s + a]
   * with a component stride n_c >= dim (the fluid's layout has n_c = dim +
   * 1); the FEValues are of a scalar FE_Q on the reference configuration.
   */
  template <int dim>
  class ConformingRegionKernel
  {
  public:
    struct Factors
    {
      double cd = 1;
      double cv = 0;
      double ca = 0;
      /// scale of the body force (load stepping)
      double load = 1;
    };

    /// Per cell: coefficient [a][i] of shape function a, component i.
    struct CellFields
    {
      const std::vector<std::array<double, dim + 1>> *displacement = nullptr;
      const std::vector<std::array<double, dim + 1>> *velocity     = nullptr;
      const std::vector<std::array<double, dim + 1>> *acceleration = nullptr;
    };

    virtual ~ConformingRegionKernel() = default;

    /**
     * Add the cell's contributions to @p R and (with @p with_matrix) to
     * @p K; @p fe_values must be reinit'ed on the cell with values,
     * gradients, JxW and (with a body force) quadrature points.
     */
    virtual void
    add_cell(const dealii::FEValues<dim> &fe_values,
             const CellFields            &fields,
             const Factors               &factors,
             const unsigned int           n_c,
             const bool                   with_matrix,
             std::vector<double>         &R,
             std::vector<double>         &K) const = 0;
  };

  /**
   * What the fluid needs from a wall that shares its mesh (conforming FSI,
   * Hsu et al. 2015, Eq. (9)): which cells are wall cells, the element
   * residual of the wall in terms of the one velocity field, and the wall's
   * boundary conditions. Implemented by the wall component.
   */
  template <int dim>
  class ConformingWall
  {
  public:
    virtual ~ConformingWall() = default;

    virtual bool
    is_wall_cell(const dealii::types::material_id id) const = 0;

    virtual const ConformingRegionKernel<dim> &
    region_kernel() const = 0;

    virtual const WallBoundaryData<dim> &
    boundary_data() const = 0;

    /// Time of the body force.
    virtual void
    set_time(const double time) const = 0;
  };

  /**
   * The wall's displacement as the conforming fluid-wall system integrates
   * it from the velocity (implemented by the fluid component): a vector of
   * the fluid's DoF handler whose velocity components hold d_{n+1} on the
   * wall cells (zero elsewhere).
   */
  template <int dim>
  class WallKinematics
  {
  public:
    virtual ~WallKinematics() = default;
    /// Polynomial degree of the velocity (known after parse_parameters()):
    /// a conforming wall's displacement has the same degree.
    virtual unsigned int
    velocity_degree() const = 0;

    virtual const dealii::DoFHandler<dim> &
    wall_dof_handler() const = 0;

    /// ghosted
    virtual const dealii::TrilinosWrappers::MPI::Vector &
    wall_displacement() const = 0;

    /// the undeformed configuration of the wall (total Lagrangian)
    virtual const dealii::Mapping<dim> &
    wall_reference_mapping() const = 0;
  };
} // namespace valvefsi

#endif
