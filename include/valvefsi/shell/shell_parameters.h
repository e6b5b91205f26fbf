#ifndef valvefsi_shell_shell_parameters_h
#define valvefsi_shell_shell_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <valvefsi/shell/kirchhoff_love.h>

#include <array>
#include <string>
#include <vector>

namespace valvefsi
{
  namespace shell
  {
    /**
     * Every entry of subsection "Shell" (documented in doc/parameters.md).
     * Location lists use '|' between items; a location is
     *   "k:e"        edge e (u0, u1, v0, v1) of patch k (from 0),
     *   "k:u0v1"     a corner of patch k,
     *   "k@u,v"      a parametric point of patch k (loads and outputs).
     */
    struct ShellParameters
    {
      // Geometry
      /// Geometry/Source
      enum class Source
      {
        generator,
        patch_file,
        smesh_files
      };
      Source                      source    = Source::generator;
      std::string                 generator = "plate";
      std::string                 arguments = "1, 1";
      std::string                 file;
      unsigned int                n_files = 1;
      std::array<unsigned int, 2> elevate{{0, 0}};
      std::array<unsigned int, 2> subdivide{{1, 1}};
      double                      merge_tolerance  = 0;
      bool                        smooth_joints    = true;
      unsigned int                extra_quadrature = 0;
      std::string                 patch_output_file;

      ShellMaterial material;
      double        mass_damping = 0;

      bool linear  = false;
      bool dynamic = false;

      // Boundary conditions (location lists)
      std::string pinned, clamped, symmetry, fixed_components, prescribed;

      // Loads
      std::string  surface_load     = "0; 0; 0";
      std::string  gravity          = "0; 0; 0";
      std::string  pressure         = "0";
      bool         follower         = true;
      std::string  pressure_patches = "all";
      std::string  point_loads, edge_loads, edge_moments;
      unsigned int load_steps = 1;

      // Nonlinear solver
      unsigned int max_iterations     = 30;
      double       relative_tolerance = 1e-9;
      double       absolute_tolerance = 1e-12;
      unsigned int max_step_halvings  = 0;

      // Initial state
      std::string initial_displacement = "0; 0; 0";
      std::string initial_velocity     = "0; 0; 0";

      // Contact
      bool   contact          = false;
      double contact_penalty  = 1e3;
      double contact_distance = 0.01;
      double contact_search   = 2;

      // Output
      std::string  points, reactions;
      unsigned int output_subdivisions = 0;
      bool         energy_output       = false;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace shell
} // namespace valvefsi

#endif
