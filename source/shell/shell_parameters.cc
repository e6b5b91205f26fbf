#include <deal.II/base/utilities.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/shell/patch_generators.h>
#include <valvefsi/shell/shell_parameters.h>

namespace valvefsi
{
  namespace shell
  {
    namespace
    {
      std::array<unsigned int, 2>
      two_integers(dealii::ParameterHandler &prm,
                   const std::string        &entry,
                   const std::string        &section)
      {
        const auto v = dealii::Utilities::split_string_list(prm.get(entry));
        std::array<unsigned int, 2> r;
        check_input(v.size() == 1 || v.size() == 2,
                    section,
                    entry,
                    "give one integer (both directions) or two (u, v).");
        for (unsigned int d = 0; d < 2; ++d)
          {
            const std::string &s = v[v.size() == 1 ? 0 : d];
            try
              {
                const int i = std::stoi(s);
                check_input(i >= 0, section, entry, "must not be negative.");
                r[d] = i;
              }
            catch (const std::logic_error &)
              {
                throw InputError(section,
                                 entry,
                                 "'" + s + "' is not an integer.");
              }
          }
        return r;
      }
    } // namespace



    void
    ShellParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("Shell");
      {
        prm.enter_subsection("Geometry");
        prm.declare_entry(
          "Source",
          "generator",
          Selection("generator|patch file|smesh files"),
          "Where the patches come from: 'generator' (a built-in exact "
          "geometry, Generator and Arguments), 'patch file' (the ValveFSI "
          "text patch format, doc/shell.md; several patches per file) or "
          "'smesh files' (tIGAr's legacy multipatch control meshes, one "
          "patch per file: File with '*' replaced by 1, ..., Number of "
          "files).");
        prm.declare_entry("Generator",
                          "plate",
                          Selection("plate|cylinder sector|hemisphere|annulus"),
                          "Built-in geometry. " + generators::documentation());
        prm.declare_entry("Arguments",
                          "1, 1",
                          Anything(),
                          "Comma-separated numbers of the generator.");
        prm.declare_entry("File",
                          "",
                          Anything(),
                          "Patch file, or smesh file name pattern with '*' "
                          "(relative to the .prm file's directory).");
        prm.declare_entry("Number of files",
                          "1",
                          Integer(1),
                          "Number of smesh files (patches).");
        prm.declare_entry("Degree elevation",
                          "0",
                          Anything(),
                          "Raise the degree of every patch by this much: one "
                          "integer for both directions or 'u, v'. The "
                          "generators give quadratic (arcs) or linear "
                          "(straight) directions.");
        prm.declare_entry("Subdivisions",
                          "1",
                          Anything(),
                          "Divide every element into this many spans (knot "
                          "insertion, after the degree elevation): one "
                          "integer or 'u, v'.");
        prm.declare_entry(
          "Merge tolerance",
          "0",
          Double(0),
          "Control points of different patches closer than this become one "
          "node (C0 joints of patches whose edges meet); 0: patches are "
          "independent.");
        prm.declare_entry(
          "Patch joints",
          "smooth",
          Selection("smooth|hinge"),
          "Merged patches: 'smooth' keeps the tangent across a shared edge "
          "continuous (the next control-point rows on both sides stay on a "
          "line with the edge row; the nets must cross the edge straight), "
          "so that bending moments pass the joint; 'hinge' joins the "
          "displacements only (C0).");
        prm.declare_entry("Extra quadrature points",
                          "0",
                          Integer(0),
                          "Gauss points per direction and element beyond "
                          "degree + 1.");
        prm.declare_entry("Write patches",
                          "",
                          Anything(),
                          "If not empty: write the refined patches in the "
                          "patch format to this file in the output "
                          "directory.");
        prm.leave_subsection();

        prm.enter_subsection("Material");
        prm.declare_entry("Model",
                          "St. Venant-Kirchhoff",
                          Selection("St. Venant-Kirchhoff|Lee-Sacks"),
                          "'St. Venant-Kirchhoff': psi = h/2 eps:C:eps + "
                          "h^3/24 kappa:C:kappa (analytic thickness "
                          "integration); 'Lee-Sacks': incompressible "
                          "psi = c0/2 (I1-3) + c1/2 (exp(c2 (I1-3)^2) - 1) "
                          "with the plane-stress condition, integrated over "
                          "Thickness points.");
        prm.declare_entry("Young's modulus", "1e7", Double(0), "E.");
        prm.declare_entry("Poisson's ratio",
                          "0.45",
                          Double(-1, 0.5),
                          "nu (St. Venant-Kirchhoff).");
        prm.declare_entry("Thickness", "0.0386", Double(0), "h.");
        prm.declare_entry("Density",
                          "1",
                          Double(0),
                          "Mass density rho (the mass per area is rho h).");
        prm.declare_entry("c0", "0", Double(0), "Lee-Sacks c0 (stress).");
        prm.declare_entry("c1", "0", Double(0), "Lee-Sacks c1 (stress).");
        prm.declare_entry("c2", "0", Double(0), "Lee-Sacks c2 (-).");
        prm.declare_entry("Thickness points",
                          "4",
                          Integer(1, 4),
                          "Gauss points through the thickness (Lee-Sacks).");
        prm.declare_entry("Mass damping",
                          "0",
                          Double(0),
                          "Damping force c rho h v per area (1/time).");
        prm.leave_subsection();

        prm.declare_entry("Analysis",
                          "nonlinear",
                          Selection("nonlinear|linear"),
                          "'nonlinear': large deformation (total "
                          "Lagrangian); 'linear': the stiffness of the "
                          "reference configuration, loads on the reference "
                          "configuration.");
        prm.declare_entry("Dynamics",
                          "static",
                          Selection("static|dynamic"),
                          "'static': each time step is an equilibrium at the "
                          "loads of its end time (load stepping by time); "
                          "'dynamic': generalized-alpha with Time/Spectral "
                          "radius, mass rho h.");

        prm.enter_subsection("Boundary conditions");
        prm.declare_entry("Pinned",
                          "",
                          Anything(),
                          "Locations ('k:edge' or 'k:corner', separated by "
                          "'|' or ',') whose control points do not move.");
        prm.declare_entry("Clamped",
                          "",
                          Anything(),
                          "Edges 'k:edge' that are pinned and do not rotate: "
                          "the next row of control points is fixed too.");
        prm.declare_entry(
          "Symmetry",
          "",
          Anything(),
          "Edges 'k:edge' on a coordinate plane of symmetry: the component "
          "normal to the plane (the axis closest to the direction across the "
          "edge) of the edge row is zero, and the other two components of the "
          "next row equal those of the edge row (no rotation about the edge); "
          "the control net must cross the plane at right angles.");
        prm.declare_entry("Fixed components",
                          "",
                          Anything(),
                          "'location:components' items, e.g. '0:u0:x | "
                          "0:u0v0:yz': these displacement components of the "
                          "location's control points are zero.");
        prm.declare_entry(
          "Prescribed displacement",
          "",
          Anything(),
          "'location:components = expression of t' items separated by '|', "
          "e.g. '0:u1:x = 0.5*t': the components of the location's control "
          "points move by the expression.");
        prm.leave_subsection();

        prm.enter_subsection("Loads");
        prm.declare_entry("Surface load",
                          "0; 0; 0",
                          Anything(),
                          "Dead force per unit reference area, 'fx; fy; fz' "
                          "of x, y, z (reference point) and t.");
        prm.declare_entry("Gravity",
                          "0; 0; 0",
                          Anything(),
                          "Acceleration of gravity 'gx; gy; gz' (of t): a "
                          "force rho h g per unit reference area.");
        prm.declare_entry("Pressure",
                          "0",
                          Anything(),
                          "Pressure p(t) pushing along the normal "
                          "x_u x x_v / |x_u x x_v| of the patches in "
                          "Pressure patches.");
        prm.declare_entry("Pressure type",
                          "follower",
                          Selection("follower|dead"),
                          "'follower': along the current normal per current "
                          "area; 'dead': along the reference normal per "
                          "reference area.");
        prm.declare_entry("Pressure patches",
                          "all",
                          Anything(),
                          "'all' or comma-separated patch numbers.");
        prm.declare_entry("Point loads",
                          "",
                          Anything(),
                          "'location = fx; fy; fz' items separated by '|' "
                          "(functions of t), the location a corner "
                          "'k:u1v0' or a point 'k@u,v'.");
        prm.declare_entry("Edge loads",
                          "",
                          Anything(),
                          "'k:edge = fx; fy; fz' items separated by '|': dead "
                          "force per unit reference length (of x, y, z, t).");
        prm.declare_entry(
          "Edge moments",
          "",
          Anything(),
          "'k:edge = m' items separated by '|': bending moment per unit "
          "reference length (of t) about the edge's reference tangent "
          "(right-handed, in the direction of increasing edge parameter).");
        prm.declare_entry("Load steps",
                          "1",
                          Integer(1),
                          "Steady scenes: the loads are applied in this many "
                          "equal increments.");
        prm.leave_subsection();

        prm.enter_subsection("Initial conditions");
        prm.declare_entry("Displacement",
                          "0; 0; 0",
                          Anything(),
                          "Initial displacement of the control points, "
                          "'ux; uy; uz' of x, y, z (at the control point).");
        prm.declare_entry("Velocity",
                          "0; 0; 0",
                          Anything(),
                          "Initial velocity of the control points.");
        prm.leave_subsection();

        prm.enter_subsection("Nonlinear solver");
        prm.declare_entry("Max iterations", "30", Integer(1), "Newton limit.");
        prm.declare_entry("Relative tolerance",
                          "1e-9",
                          Double(0),
                          "Converged when the residual of the free DoFs is "
                          "below this times max(|f_ext|, |f_int|) ...");
        prm.declare_entry("Absolute tolerance",
                          "1e-12",
                          Double(0),
                          "... or below this.");
        prm.declare_entry("Step halvings",
                          "0",
                          Integer(0),
                          "Static steps: if Newton fails, retry the load "
                          "increment in halves up to this many times.");
        prm.leave_subsection();

        prm.enter_subsection("Contact");
        prm.declare_entry("Enabled",
                          "false",
                          Bool(),
                          "Penalty contact between different patches.");
        prm.declare_entry("Penalty",
                          "1e3",
                          Double(0),
                          "k_c: force per area k_c (r_c - d)^2 / r_c "
                          "pushing a point and its closest point on another "
                          "patch apart when their signed distance d < r_c.");
        prm.declare_entry("Distance",
                          "0.01",
                          Double(0),
                          "r_c, the contact activation distance.");
        prm.declare_entry("Search factor",
                          "2",
                          Double(1),
                          "Elements whose bounding box is within this times "
                          "r_c of a point are searched for its closest "
                          "point.");
        prm.leave_subsection();

        prm.enter_subsection("Output");
        prm.declare_entry("Points",
                          "",
                          Anything(),
                          "'name = k@u,v' items separated by '|': the "
                          "displacement at these points goes to "
                          "functionals.csv as name_ux, name_uy, name_uz.");
        prm.declare_entry("Reactions",
                          "",
                          Anything(),
                          "'name = location' items separated by '|': the "
                          "sum of the residual f_int - f_ext (with inertia "
                          "and contact forces in dynamic or contact scenes: "
                          "the reaction on constrained control points) as "
                          "name_Rx, ...");
        prm.declare_entry("Subdivisions",
                          "0",
                          Integer(0),
                          "Field output samples every element on this many "
                          "subdivisions per direction (0: the degree).");
        prm.declare_entry("Energy",
                          "false",
                          Bool(),
                          "Write kinetic_energy and strain_energy.");
        prm.leave_subsection();
      }
      prm.leave_subsection();
    }



    void
    ShellParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Shell");
      {
        prm.enter_subsection("Geometry");
        const std::string source_name = prm.get("Source");
        source    = source_name == "patch file"  ? Source::patch_file :
                    source_name == "smesh files" ? Source::smesh_files :
                                                   Source::generator;
        generator = prm.get("Generator");
        arguments = prm.get("Arguments");
        file      = prm.get("File");
        n_files   = prm.get_integer("Number of files");
        elevate   = two_integers(prm, "Degree elevation", "Shell/Geometry");
        subdivide = two_integers(prm, "Subdivisions", "Shell/Geometry");
        for (unsigned int d = 0; d < 2; ++d)
          check_input(subdivide[d] >= 1,
                      "Shell/Geometry",
                      "Subdivisions",
                      "must be at least 1.");
        merge_tolerance   = prm.get_double("Merge tolerance");
        smooth_joints     = prm.get("Patch joints") == "smooth";
        extra_quadrature  = prm.get_integer("Extra quadrature points");
        patch_output_file = prm.get("Write patches");
        check_input(source == Source::generator || !file.empty(),
                    "Shell/Geometry",
                    "File",
                    "a file is needed for Source = " + source_name + ".");
        prm.leave_subsection();

        prm.enter_subsection("Material");
        material.model     = material_model_from_string(prm.get("Model"));
        material.young     = prm.get_double("Young's modulus");
        material.poisson   = prm.get_double("Poisson's ratio");
        material.thickness = prm.get_double("Thickness");
        material.density   = prm.get_double("Density");
        material.c0        = prm.get_double("c0");
        material.c1        = prm.get_double("c1");
        material.c2        = prm.get_double("c2");
        material.thickness_points = prm.get_integer("Thickness points");
        mass_damping              = prm.get_double("Mass damping");
        check_input(material.thickness > 0,
                    "Shell/Material",
                    "Thickness",
                    "must be positive.");
        check_input(material.model != ShellMaterial::Model::lee_sacks ||
                      material.c0 + material.c1 > 0,
                    "Shell/Material",
                    "c0",
                    "the Lee-Sacks material needs c0 > 0 or c1 > 0.");
        check_input(material.model !=
                        ShellMaterial::Model::st_venant_kirchhoff ||
                      material.young > 0,
                    "Shell/Material",
                    "Young's modulus",
                    "must be positive.");
        prm.leave_subsection();

        linear  = prm.get("Analysis") == "linear";
        dynamic = prm.get("Dynamics") == "dynamic";

        prm.enter_subsection("Boundary conditions");
        pinned           = prm.get("Pinned");
        clamped          = prm.get("Clamped");
        symmetry         = prm.get("Symmetry");
        fixed_components = prm.get("Fixed components");
        prescribed       = prm.get("Prescribed displacement");
        prm.leave_subsection();

        prm.enter_subsection("Loads");
        surface_load     = prm.get("Surface load");
        gravity          = prm.get("Gravity");
        pressure         = prm.get("Pressure");
        follower         = prm.get("Pressure type") == "follower";
        pressure_patches = prm.get("Pressure patches");
        point_loads      = prm.get("Point loads");
        edge_loads       = prm.get("Edge loads");
        edge_moments     = prm.get("Edge moments");
        load_steps       = prm.get_integer("Load steps");
        prm.leave_subsection();

        prm.enter_subsection("Initial conditions");
        initial_displacement = prm.get("Displacement");
        initial_velocity     = prm.get("Velocity");
        prm.leave_subsection();

        prm.enter_subsection("Nonlinear solver");
        max_iterations     = prm.get_integer("Max iterations");
        relative_tolerance = prm.get_double("Relative tolerance");
        absolute_tolerance = prm.get_double("Absolute tolerance");
        max_step_halvings  = prm.get_integer("Step halvings");
        prm.leave_subsection();

        prm.enter_subsection("Contact");
        contact          = prm.get_bool("Enabled");
        contact_penalty  = prm.get_double("Penalty");
        contact_distance = prm.get_double("Distance");
        contact_search   = prm.get_double("Search factor");
        check_input(!contact || contact_distance > 0,
                    "Shell/Contact",
                    "Distance",
                    "must be positive when contact is enabled.");
        prm.leave_subsection();

        prm.enter_subsection("Output");
        points              = prm.get("Points");
        reactions           = prm.get("Reactions");
        output_subdivisions = prm.get_integer("Subdivisions");
        energy_output       = prm.get_bool("Energy");
        prm.leave_subsection();
      }
      prm.leave_subsection();
    }
  } // namespace shell
} // namespace valvefsi
