#ifndef valvefsi_fluid_fluid_parameters_h
#define valvefsi_fluid_fluid_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <valvefsi/core/input_file.h>
#include <valvefsi/fluid/stabilization.h>
#include <valvefsi/linear_algebra/newton_parameters.h>

#include <string>

namespace valvefsi
{
  /**
   * Subsection "Fluid" except the boundary conditions, the solvers and the
   * functionals, which have their own classes.
   */
  struct FluidParameters
  {
    double       density           = 1.0;
    double       viscosity         = 1e-3; ///< dynamic viscosity mu
    unsigned int degree            = 1;
    unsigned int quadrature_points = 0; ///< 0: degree + 1
    /// Jacobian operator = matrix-free (MatrixFreeVms in GMRES)
    bool matrix_free = false;
    /// Preconditioner matrix = Q1 iso Q2 (with matrix_free and degree 2)
    bool        q1_iso_preconditioner = false;
    std::string body_force; ///< per unit mass

    std::string initial_velocity;
    std::string initial_pressure;
    std::string initial_velocity_rate;

    /// Pressure constraint/Type: none, or p = 0 at the node nearest a point
    bool                    pressure_pin = false;
    std::string             pressure_point;
    StabilizationParameters stabilization;
    NewtonParameters        newton;

    static void
    declare_parameters(dealii::ParameterHandler &prm, const unsigned int dim);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    double
    kinematic_viscosity() const
    {
      return viscosity / density;
    }
  };
} // namespace valvefsi

#endif
