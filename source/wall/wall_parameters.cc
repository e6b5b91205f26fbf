#include <valvefsi/core/expression.h>
#include <valvefsi/core/input_error.h>
#include <valvefsi/geometry/mesh_generator_registry.h>
#include <valvefsi/wall/wall_parameters.h>

namespace valvefsi
{
  const BoundaryDisplacementParameters::Choices &
  WallParameters::boundary_choices()
  {
    using Type = BoundaryDisplacementParameters::Type;
    static const BoundaryDisplacementParameters::Choices choices = {
      {Type::free,
       Type::fixed,
       Type::slide,
       Type::displacement,
       Type::traction},
      Type::free,
      "Condition on the wall's faces of this boundary: 'free' (zero "
      "traction), 'fixed' (d = 0), 'slide' (zero normal displacement, "
      "free in the plane: inlet and outlet rings of an artery), "
      "'displacement' (d = Displacement), 'traction' (the dead load "
      "Traction per unit reference area). Faces of fluid cells follow the "
      "fluid's conditions.",
      "d(X, t) for Type = displacement.",
      "First Piola-Kirchhoff traction per unit reference "
      "area (dead load) for Type = traction."};
    return choices;
  }



  void
  WallParameters::declare_parameters(dealii::ParameterHandler &prm,
                                     const InputFile          &input,
                                     const unsigned int        dim)
  {
    using namespace dealii::Patterns;
    if (dim == 2)
      register_solid_materials<2>();
    else
      register_solid_materials<3>();
    const std::string materials =
      dim == 2 ? SolidMaterialRegistry<2>::instance().names_list("|") :
                 SolidMaterialRegistry<3>::instance().names_list("|");
    const std::string material_doc =
      dim == 2 ? SolidMaterialRegistry<2>::instance().documentation() :
                 SolidMaterialRegistry<3>::instance().documentation();

    prm.enter_subsection("Wall");
    prm.declare_entry("Material",
                      "neo-Hookean",
                      Selection(materials),
                      "Hyperelastic law of the wall: " + material_doc +
                        "In 2D the state is plane strain.");
    prm.declare_entry("Elastic constants",
                      "E and nu",
                      Selection("E and nu|mu and kappa"),
                      "Which pair of constants defines the material: "
                      "Young modulus and Poisson ratio, or Shear modulus and "
                      "Bulk modulus (mu = E/(2(1+nu)), kappa = E/(3(1-2nu)), "
                      "lambda = kappa - 2 mu/3).");
    prm.declare_entry("Young modulus",
                      "1e7",
                      Double(0),
                      "E (with Elastic constants = E and nu); the paper's "
                      "artery: 1e7 dyn/cm^2.");
    prm.declare_entry("Poisson ratio",
                      "0.45",
                      Double(-0.999, 0.4999),
                      "nu (with Elastic constants = E and nu).");
    prm.declare_entry("Shear modulus",
                      "1e6",
                      Double(0),
                      "mu (with Elastic constants = mu and kappa).");
    prm.declare_entry("Bulk modulus",
                      "1e7",
                      Double(0),
                      "kappa (with Elastic constants = mu and kappa).");
    prm.declare_entry("Density",
                      "1",
                      Double(0),
                      "Mass density rho in the reference configuration.");
    prm.declare_entry("Damping",
                      "0",
                      Double(0),
                      "Mass-proportional damping a in rho (d2y/dt2 + a "
                      "dy/dt) (Hsu et al. 2015, Eq. (40); the paper's "
                      "artery: 1e4 1/s).");
    prm.declare_entry("Body force",
                      zero_expression(dim),
                      Anything(),
                      "Body force per unit mass f(X, t) (e.g. gravity 0; -2), "
                      "a muParser expression per component of the reference "
                      "coordinates and t.");
    prm.declare_entry("Degree",
                      "0",
                      Integer(0, 4),
                      "Polynomial degree of the displacement; 0: Fluid/Degree "
                      "when the scene has a fluid (the velocity is one field "
                      "across the interface), 2 otherwise.");
    prm.declare_entry("Material ids",
                      "",
                      Anything(),
                      "Comma-separated material ids of the wall's cells; "
                      "empty: all cells when the scene has no fluid, and the "
                      "cells the generator marks as solid (material id 1) "
                      "when it has one.");
    prm.declare_entry("Initial displacement",
                      zero_expression(dim),
                      Anything(),
                      "d(X, 0), per component.");
    prm.declare_entry("Initial velocity",
                      zero_expression(dim),
                      Anything(),
                      "v(X, 0), per component (e.g. a free-vibration test).");
    prm.declare_entry("Displacement points",
                      "",
                      Anything(),
                      "Named reference points whose displacement is written "
                      "to functionals.csv as ux(<name>), uy(<name>)[, "
                      "uz(<name>)]: 'A: 0.6, 0.2; B: ...'.");
    prm.declare_entry("Energy",
                      "false",
                      Bool(),
                      "Write the stored, kinetic and total energy of the "
                      "wall (strain_energy, kinetic_energy, energy).");
    prm.declare_entry("Exact displacement",
                      "",
                      Anything(),
                      "Verification: an exact displacement d(X, t) (one "
                      "expression per component); the columns L2_d_error and "
                      "H1_d_error of functionals.csv then hold the L2 norm of "
                      "the error and of its gradient. Empty: none.");
    prm.declare_entry("Fixed region",
                      "",
                      Anything(),
                      "Wall nodes held fixed wherever this expression of the "
                      "reference coordinates is positive (e.g. the band where "
                      "a valve's stent is sutured: 'abs(z - 5) < 0.5 ? 1 : "
                      "-1'); empty: none. Only nodes of wall cells are held, "
                      "including those on the fluid-wall interface.");
    prm.declare_entry("Load steps",
                      "1",
                      Integer(1),
                      "Steady problems: the loads (body force, tractions and "
                      "prescribed displacements) are applied in this many "
                      "equal increments, each solved by Newton from the "
                      "previous one (large deformations).");
    NewtonParameters::declare_parameters(prm);
    LinearSolverParameters::declare_parameters(prm, "direct");

    BoundaryDisplacementParameters::declare_boundary_subsections(
      prm, names_to_declare(input), boundary_choices(), dim);
    prm.leave_subsection();
  }



  void
  WallParameters::parse_parameters(dealii::ParameterHandler &prm,
                                   const BoundaryNames      &names,
                                   const bool                steady)
  {
    prm.enter_subsection("Wall");
    material = prm.get("Material");
    if (prm.get("Elastic constants") == "E and nu")
      constants =
        ElasticConstants::from_young_poisson(prm.get_double("Young modulus"),
                                             prm.get_double("Poisson ratio"));
    else
      {
        const double mu    = prm.get_double("Shear modulus");
        const double kappa = prm.get_double("Bulk modulus");
        check_input(mu > 0,
                    "Wall",
                    "Shear modulus",
                    "must be positive with Elastic constants = mu and kappa.");
        check_input(kappa > 0,
                    "Wall",
                    "Bulk modulus",
                    "must be positive with Elastic constants = mu and kappa.");
        constants = ElasticConstants::from_shear_bulk(mu, kappa);
      }
    check_input(constants.mu > 0,
                "Wall",
                "Young modulus",
                "must be positive (the shear modulus E/(2(1+nu)) is zero).");
    density              = prm.get_double("Density");
    damping              = prm.get_double("Damping");
    body_force           = prm.get("Body force");
    degree               = prm.get_integer("Degree");
    material_ids         = prm.get("Material ids");
    initial_displacement = prm.get("Initial displacement");
    initial_velocity     = prm.get("Initial velocity");
    displacement_points  = prm.get("Displacement points");
    energy               = prm.get_bool("Energy");
    load_steps           = prm.get_integer("Load steps");
    exact_displacement   = prm.get("Exact displacement");
    fixed_region         = prm.get("Fixed region");
    newton.parse_parameters(prm);
    linear.parse_parameters(prm, steady);
    check_input(linear.preconditioner !=
                  LinearSolverParameters::Preconditioner::block,
                "Wall/Linear solver",
                "Preconditioner",
                "'block' splits a velocity-pressure system; the wall's "
                "displacement system has one block (use ilu, amg or lu).");
    check_input(linear.preconditioner !=
                  LinearSolverParameters::Preconditioner::p_multigrid,
                "Wall/Linear solver",
                "Preconditioner",
                "'p-multigrid' is the matrix-free fluid's; the wall's "
                "displacement system is assembled (use ilu, amg or lu).");
    boundaries = BoundaryDisplacementParameters::parse_boundary_subsections(
      prm, names, boundary_choices());
    prm.leave_subsection();
  }
} // namespace valvefsi
