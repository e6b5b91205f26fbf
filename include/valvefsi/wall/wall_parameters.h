#ifndef valvefsi_wall_wall_parameters_h
#define valvefsi_wall_wall_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <valvefsi/core/boundary_displacement.h>
#include <valvefsi/core/boundary_names.h>
#include <valvefsi/core/input_file.h>
#include <valvefsi/linear_algebra/linear_solver.h>
#include <valvefsi/linear_algebra/newton_parameters.h>
#include <valvefsi/wall/solid_material.h>

#include <map>
#include <string>

namespace valvefsi
{
  /**
   * Subsection "Wall": the hyperelastic solid (artery wall, or a solid
   * benchmark body) and its boundary conditions.
   */
  struct WallParameters
  {
    std::string      material = "neo-Hookean";
    ElasticConstants constants;
    double           density = 1;
    double           damping = 0;  ///< a of rho (y'' + a y')
    std::string      body_force;   ///< per unit mass, reference configuration
    unsigned int     degree = 0;   ///< 0: Fluid/Degree (FSI) or 2 (alone)
    std::string      material_ids; ///< cells of the wall; "": see doc
    std::string      initial_displacement;
    std::string      initial_velocity;
    std::string      displacement_points; ///< "A: x, y; B: ..."
    bool             energy     = false;  ///< energy columns
    unsigned int     load_steps = 1;      ///< steady: load increments
    std::string      exact_displacement;  ///< "": no error functionals
    std::string      fixed_region;        ///< "": none; else f(X) > 0
    NewtonParameters newton;
    LinearSolverParameters linear;

    /// Boundary conditions/<name>, by name
    std::map<std::string, BoundaryDisplacementParameters> boundaries;

    /// The types (free | fixed | slide | displacement | traction) and the
    /// documentation of the wall's boundary conditions.
    static const BoundaryDisplacementParameters::Choices &
    boundary_choices();

    static void
    declare_parameters(dealii::ParameterHandler &prm,
                       const InputFile          &input,
                       const unsigned int        dim);

    /// @p steady: the scene is steady (resolves Linear solver/Preconditioner
    /// = auto, see LinearSolverParameters::resolve()).
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const BoundaryNames      &names,
                     const bool                steady);
  };
} // namespace valvefsi

#endif
