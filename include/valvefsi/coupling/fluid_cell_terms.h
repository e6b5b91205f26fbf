#ifndef valvefsi_coupling_fluid_cell_terms_h
#define valvefsi_coupling_fluid_cell_terms_h

#include <deal.II/base/types.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>

#include <array>
#include <vector>

namespace valvefsi
{
  /**
   * Additional contributions to the fluid's cell residual and Jacobian, on
   * top of the ALE-VMS terms: the fluid's assembler asks every term it holds
   * whether it acts on a (fluid, not wall) cell and, if so, lets it add to
   * the cell's block storage. The immersed shell-fluid coupling is the
   * intended implementer (per cell: the shell points inside, their
   * reference coordinates and weights, the shell velocity, normal, the
   * multiplier and the penalties of the DAL method), which is why the
   * interface lives here in coupling/ and speaks only deal.II.
   *
   * The layout is that of the fluid's element kernels: the velocity-pressure
   * element is addressed by (component c, scalar basis function a) of a
   * scalar element (Cell::scalar_fe; c = dim is the pressure, n_c = dim + 1
   * components), and the results go into
   *   R[c n_s + a]                        residual
   *   K[((c n_c + d) n_s + b) n_s + a]    d R_{c,a} / d x_{d,b}
   * where x are the unknowns u_{n+1} and the pressure; the velocity at the
   * residual's time level is u_{n+alpha_f} with d u_{n+alpha_f}/d u_{n+1} =
   * Cell::cf, its rate udot_{n+alpha_m} with d udot/d u_{n+1} = Cell::cm.
   */
  template <int dim>
  class FluidCellTerms
  {
  public:
    /// Coefficients [a][c] of the scalar shape function a in component c.
    using Coefficients = std::vector<std::array<double, dim + 1>>;

    /// What the assembler knows about the cell it is assembling.
    struct Cell
    {
      typename dealii::Triangulation<dim>::active_cell_iterator cell;
      /// the scalar FE_Q(k) whose shape functions index the blocks
      const dealii::FiniteElement<dim> *scalar_fe = nullptr;
      /// the configuration the fluid is assembled on (moving mesh: current)
      const dealii::Mapping<dim> *mapping = nullptr;
      /// scalar_fe on the cell's quadrature, reinit'ed on this cell with
      /// values, gradients, hessians, JxW, quadrature points and inverse
      /// Jacobians (in that mapping)
      const dealii::FEValues<dim> *fe_values = nullptr;
      /// the cell's DoF indices in the fluid's system numbering, and for
      /// each block (c, a) its position in that list:
      /// (*dof_indices)[(*system_index)[c][a]]
      const std::vector<dealii::types::global_dof_index> *dof_indices = nullptr;
      const std::array<std::vector<unsigned int>, dim + 1> *system_index =
        nullptr;
      /// velocity (at the residual's time level) and pressure unknown
      const Coefficients *state = nullptr;
      /// du/dt at t_{n+alpha_m} (nullptr: steady problem)
      const Coefficients *rate = nullptr;
      /// mesh velocity (nullptr: fixed mesh)
      const Coefficients *mesh_velocity = nullptr;
      double              cf            = 1;
      double              cm            = 0;
      double              time          = 0; ///< of the data (t_{n+alpha_f})
      unsigned int        n_s = 0; ///< scalar shape functions per cell
      unsigned int        n_c = dim + 1;
    };

    virtual ~FluidCellTerms() = default;

    /// Whether add_cell() adds anything on @p cell (asked for every locally
    /// owned fluid cell the assembler visits; keep it cheap).
    virtual bool
    acts_on(const typename dealii::Triangulation<dim>::active_cell_iterator
              &cell) const = 0;

    /**
     * The factor s > 0 on tau_M on @p cell (Hsu et al. 2015, Eq. (15):
     * 1/sqrt(s_shell) in a band around an immersed shell); the assembler
     * multiplies the factors of all terms with the Fluid/Stabilization/Scaling
     * expression. Asked for every locally owned fluid cell.
     */
    virtual double
    tau_m_scaling(
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
      const
    {
      (void)cell;
      return 1.0;
    }

    /**
     * Add the term's contributions on @p cell to @p R and, with
     * @p with_matrix, to @p K (block storage above; both already hold the
     * other terms of the cell: add, never overwrite).
     */
    virtual void
    add_cell(const Cell          &cell,
             const bool           with_matrix,
             std::vector<double> &R,
             std::vector<double> &K) const = 0;
  };
} // namespace valvefsi

#endif
