#include <deal.II/base/utilities.h>

#include <valvefsi/core/expression.h>
#include <valvefsi/core/input_error.h>
#include <valvefsi/fluid/fluid_parameters.h>

namespace valvefsi
{
  void
  StabilizationParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Stabilization");
    prm.declare_entry("C_t",
                      "4",
                      Double(0),
                      "Time-step constant of tau_M (Hsu et al. 2015: 4).");
    prm.declare_entry(
      "C_c",
      "1",
      Double(1e-6),
      "Factor of tau_C = (C_c tau_M tr G)^{-1} (Hsu et al. 2015 and Bazilevs "
      "et al. 2007: 1); a larger C_c weakens the divergence penalty.");
    prm.declare_entry(
      "C_I",
      "auto",
      Anything(),
      "Inverse-estimate constant of tau_M for the metric G of the parent "
      "element [-1,1]^dim; 'auto' = 6 k^4 (6 for Q1, 96 for Q2), or a "
      "positive number.");
    prm.declare_entry("Scaling",
                      "1",
                      Anything(),
                      "Factor s(x,t) >= 1 on tau_M (expression of x, y(, z), "
                      "t); the immersed-shell coupling raises it near the "
                      "shell.");
    prm.declare_entry("Cross terms",
                      "true",
                      Bool(),
                      "Include the VMS cross term rho w.(u'.grad u).");
    prm.declare_entry("Reynolds stress",
                      "true",
                      Bool(),
                      "Include the VMS Reynolds-stress term "
                      "-rho grad w : (u' x u').");
    prm.declare_entry("Tau bar term",
                      "true",
                      Bool(),
                      "Include rho taubar (u'.grad w).(u'.grad u), taubar = "
                      "(u'.G u')^{-1/2} (Bazilevs et al. 2007).");
    prm.leave_subsection();
  }



  void
  StabilizationParameters::parse_parameters(dealii::ParameterHandler &prm,
                                            const unsigned int        degree)
  {
    const std::string section = "Fluid/Stabilization";
    prm.enter_subsection("Stabilization");
    C_t                  = prm.get_double("C_t");
    C_c                  = prm.get_double("C_c");
    const std::string ci = prm.get("C_I");
    scaling              = prm.get("Scaling");
    cross_terms          = prm.get_bool("Cross terms");
    reynolds_stress      = prm.get_bool("Reynolds stress");
    tau_bar_term         = prm.get_bool("Tau bar term");
    prm.leave_subsection();
    C_I = parse_auto_or_positive(ci,
                                 6.0 * std::pow(double(degree), 4),
                                 section,
                                 "C_I");
  }



  void
  FluidParameters::declare_parameters(dealii::ParameterHandler &prm,
                                      const unsigned int        dim)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Fluid");
    prm.declare_entry("Density", "1", Double(0), "Mass density rho.");
    prm.declare_entry("Viscosity",
                      "1e-3",
                      Double(0),
                      "Dynamic viscosity mu (kinematic nu = mu / rho).");
    prm.declare_entry("Degree",
                      "1",
                      Integer(1, 2),
                      "Polynomial degree k of the equal-order Q_k-Q_k "
                      "velocity-pressure element.");
    prm.declare_entry("Quadrature points",
                      "0",
                      Integer(0, 10),
                      "Gauss points per direction; 0 means k + 1.");
    prm.declare_entry(
      "Jacobian operator",
      "matrix",
      Selection("matrix|matrix-free"),
      "What GMRES multiplies with: 'matrix', the assembled Jacobian; "
      "'matrix-free', the exact Jacobian of the current iterate applied by "
      "sum factorization (MatrixFreeVms), so that every Newton step is "
      "exact and the matrix is assembled only when the preconditioner is "
      "built (Jacobian update then has no effect); the residual's cell "
      "terms are evaluated by sum factorization as well. For fluid cells, "
      "on fixed or moving meshes, whose boundary terms do not enter the "
      "matrix: no wall, no immersed terms, no Nitsche conditions, no "
      "backflow stabilization, GMRES only.");
    prm.declare_entry(
      "Preconditioner matrix",
      "Jacobian",
      Selection("Jacobian|Q1 iso Q2"),
      "The matrix the matrix-free Jacobian's preconditioner is built from: "
      "'Jacobian', the assembled Jacobian of the Q_k-Q_k equations; 'Q1 iso "
      "Q2', the Jacobian of the Q1-Q1 equations on the 2^dim sub-cells whose "
      "vertices are the nodes of each Q2 cell (the same unknowns: Q1 on the "
      "mesh refined once, with the Q2 cells' tau_M, tau_C and taubar), with "
      "3^dim instead of up to 5^dim nodal couplings per row: half the "
      "memory, a cheaper setup and, with the AMG, fewer GMRES iterations "
      "than the Q2 Jacobian's AMG on large meshes (Womersley: from 89k DoFs; "
      "at 12k the Q2 Jacobian's AMG is faster); the block preconditioner "
      "does not work with it (doc/benchmarks/throughput.md, "
      "iterations.md). Needs Jacobian operator = matrix-free and Degree = "
      "2.");
    prm.declare_entry("Body force",
                      zero_expression(dim),
                      Anything(),
                      "Body force per unit mass f(x,t), one expression per "
                      "component separated by ';'.");
    prm.enter_subsection("Initial conditions");
    prm.declare_entry("Velocity",
                      zero_expression(dim),
                      Anything(),
                      "Initial velocity u(x, t0).");
    prm.declare_entry("Pressure",
                      "0",
                      Anything(),
                      "Initial pressure p(x, t0) (used for the pressure at "
                      "t_{n+1}, see doc/design.md).");
    prm.declare_entry("Velocity time derivative",
                      zero_expression(dim),
                      Anything(),
                      "Initial du/dt(x, t0) for generalized-alpha; zero is "
                      "consistent for a start from rest.");
    prm.leave_subsection();
    prm.enter_subsection("Pressure constraint");
    prm.declare_entry("Type",
                      "none",
                      Selection("none|point"),
                      "'point' fixes the pressure to zero at the pressure "
                      "node closest to Point (needed when the velocity is "
                      "prescribed on the whole boundary).");
    prm.declare_entry("Point",
                      "",
                      Anything(),
                      "Coordinates 'x, y(, z)' for Type = point.");
    prm.leave_subsection();
    StabilizationParameters::declare_parameters(prm);
    NewtonParameters::declare_parameters(prm);
    prm.leave_subsection();
  }



  void
  FluidParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Fluid");
    density               = prm.get_double("Density");
    viscosity             = prm.get_double("Viscosity");
    degree                = prm.get_integer("Degree");
    quadrature_points     = prm.get_integer("Quadrature points");
    matrix_free           = prm.get("Jacobian operator") == "matrix-free";
    q1_iso_preconditioner = prm.get("Preconditioner matrix") == "Q1 iso Q2";
    body_force            = prm.get("Body force");
    prm.enter_subsection("Initial conditions");
    initial_velocity      = prm.get("Velocity");
    initial_pressure      = prm.get("Pressure");
    initial_velocity_rate = prm.get("Velocity time derivative");
    prm.leave_subsection();
    prm.enter_subsection("Pressure constraint");
    pressure_pin   = prm.get("Type") == "point";
    pressure_point = prm.get("Point");
    prm.leave_subsection();
    stabilization.parse_parameters(prm, degree);
    newton.parse_parameters(prm);
    prm.leave_subsection();
    check_input(density > 0, "Fluid", "Density", "must be positive.");
    check_input(viscosity > 0, "Fluid", "Viscosity", "must be positive.");
    check_input(!q1_iso_preconditioner || matrix_free,
                "Fluid",
                "Preconditioner matrix",
                "'Q1 iso Q2' needs Fluid/Jacobian operator = matrix-free (the "
                "assembled Jacobian is GMRES's operator and its "
                "preconditioner's matrix).");
    check_input(!q1_iso_preconditioner || degree == 2,
                "Fluid",
                "Preconditioner matrix",
                "'Q1 iso Q2' needs Fluid/Degree = 2.");
  }
} // namespace valvefsi
