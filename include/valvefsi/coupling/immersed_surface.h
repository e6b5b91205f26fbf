#ifndef valvefsi_coupling_immersed_surface_h
#define valvefsi_coupling_immersed_surface_h

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <vector>

namespace valvefsi
{
  /**
   * What an immersed surface (the Kirchhoff-Love shell) offers the immersed
   * coupling (Hsu et al. 2015, Sec. 2.4): its Gauss points, one per
   * quadrature point of every element of every patch, in a fixed order,
   * and a way to receive the coupling tractions at these points.
   *
   * The time level of the coupling is that of the residuals of the
   * generalized-alpha step, t_{n+alpha_f}: positions, normals and area
   * weights of the displacement u_{n+alpha_f} of the current iterate, the
   * velocity v_{n+alpha_f}. The kinematic constraint (and the multiplier
   * update) is measured with v_{n+1} of the iterate.
   *
   * The surface is 3D and replicated on every MPI rank (every rank holds
   * all points, the same values everywhere).
   */
  class ImmersedSurface
  {
  public:
    struct Points
    {
      std::vector<dealii::Point<3>>     position; ///< at t_{n+alpha_f}
      std::vector<dealii::Tensor<1, 3>> normal;   ///< unit, at t_{n+alpha_f}
      std::vector<double> weight; ///< Gauss weight x current area element
      std::vector<dealii::Tensor<1, 3>> velocity;     ///< v_{n+alpha_f}
      std::vector<dealii::Tensor<1, 3>> new_velocity; ///< v_{n+1}
    };

    /**
     * The load of the coupling at every point: the force (per point, area
     * weight included) acting on the surface is
     *   f_i = force_i - stiffness_i v_i(n+alpha_f),
     * linear in the surface's own velocity, so that the surface can
     * assemble its exact tangent (d f_i / d u = -stiffness_i dv/du).
     */
    struct Load
    {
      std::vector<dealii::Tensor<1, 3>>          force;
      std::vector<dealii::SymmetricTensor<2, 3>> stiffness;
    };

    virtual ~ImmersedSurface() = default;

    virtual unsigned int
    n_immersed_points() const = 0;

    /// The points at the current iterate (the last predict or solve).
    virtual void
    immersed_points(Points &points) const = 0;

    /// Changes whenever the iterate (and so the points) changes.
    virtual unsigned long
    immersed_version() const = 0;

    /// The load of the following solves and residuals (replaces the last).
    virtual void
    set_immersed_load(const Load &load) = 0;

    /// The total force the surface's residual received from the load at
    /// its last assembly, summed over its DoFs (force balance check).
    virtual dealii::Tensor<1, 3>
    immersed_force() const = 0;
  };
} // namespace valvefsi

#endif
