#include <deal.II/base/utilities.h>

#include <valvefsi/app/scene_parameters.h>
#include <valvefsi/core/input_error.h>

namespace valvefsi
{
  // ----------------------------------------------------------------------
  // SceneParameters
  // ----------------------------------------------------------------------
  void
  SceneParameters::declare_parameters(dealii::ParameterHandler &prm,
                                      const std::string        &names,
                                      const std::string        &documentation)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Scene");
    prm.declare_entry("Dimension",
                      "2",
                      Integer(2, 3),
                      "Space dimension of the scene (2 or 3).");
    prm.declare_entry("Components",
                      "fluid",
                      MultipleSelection(names),
                      "The physics components of the scene, comma-separated. "
                      "Only these are allocated and solved. " +
                        documentation);
    prm.declare_entry(
      "Constants",
      "",
      Anything(),
      "Named constants usable in every expression of the scene, e.g. "
      "'U=0.3, H=0.41' (then --set \"Scene/Constants=U=0.45, H=0.41\" "
      "changes them for a sweep).");
    prm.declare_entry("Output directory",
                      "output",
                      Anything(),
                      "Directory of functionals.csv, run.json and the field "
                      "output (created if missing; --output-dir overrides).");
    prm.declare_entry("Verbosity",
                      "normal",
                      Selection("quiet|normal|verbose"),
                      "'quiet': only errors; 'normal': one line per step; "
                      "'verbose': also every Newton iteration.");
    prm.enter_subsection("Coupling");
    prm.declare_entry(
      "Iterations",
      "1",
      Integer(1),
      "Block-iterative coupling of a time step (Hsu et al. 2015, Sec. 4): "
      "at most this many passes over the components (fluid with a "
      "conforming wall, then mesh motion, ...), each solving its equations "
      "with the others' latest iterates.");
    prm.declare_entry(
      "Tolerance",
      "0",
      Double(0),
      "Stop the passes when every component's coupled residual (the "
      "fluid's full nonlinear residual on the moved mesh) is below this "
      "fraction of that component's own residual at the step's predictor "
      "(so residuals of different units are never mixed); 0: always make "
      "Iterations passes. The largest ratio of every pass is reported "
      "(verbose) and the last one in the progress line and in "
      "functionals.csv (coupling_residual).");
    prm.leave_subsection();
    prm.leave_subsection();

    prm.enter_subsection("Output");
    prm.declare_entry("Format",
                      "vtu",
                      Selection("vtu|xdmf|none"),
                      "Field output: 'vtu' (VTU pieces + PVTU + PVD), 'xdmf' "
                      "(HDF5 + XDMF), 'none'.");
    prm.declare_entry("Interval",
                      "1",
                      Integer(0),
                      "Write fields every this many steps (0: only the final "
                      "state). Functionals are written every step.");
    prm.leave_subsection();

    prm.enter_subsection("Geometry");
    prm.declare_entry("Mapping degree",
                      "0",
                      Integer(0, 4),
                      "Degree of the polynomial mapping of the cells (curved "
                      "boundaries); 0 means the degree of the fluid element.");
    prm.leave_subsection();
  }



  void
  SceneParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    dimension  = prm.get_integer("Dimension");
    components = dealii::Utilities::split_string_list(prm.get("Components"));
    constants  = prm.get("Constants");
    output_directory    = prm.get("Output directory");
    const std::string v = prm.get("Verbosity");
    verbosity           = v == "quiet" ? 0 : (v == "normal" ? 1 : 2);
    prm.enter_subsection("Coupling");
    coupling_iterations = prm.get_integer("Iterations");
    coupling_tolerance  = prm.get_double("Tolerance");
    prm.leave_subsection();
    prm.leave_subsection();
    prm.enter_subsection("Output");
    output_format   = parse_output_format(prm.get("Format"));
    output_interval = prm.get_integer("Interval");
    prm.leave_subsection();
    prm.enter_subsection("Geometry");
    mapping_degree = prm.get_integer("Mapping degree");
    prm.leave_subsection();
    check_input(!components.empty(),
                "Scene",
                "Components",
                "at least one component is needed.");
  }
} // namespace valvefsi
