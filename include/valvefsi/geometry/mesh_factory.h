#ifndef valvefsi_geometry_mesh_factory_h
#define valvefsi_geometry_mesh_factory_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>

#include <valvefsi/core/boundary_names.h>
#include <valvefsi/core/expression.h>
#include <valvefsi/geometry/pipe_generator.h>

#include <string>

namespace valvefsi
{
  /**
   * Subsection "Geometry": where the mesh comes from, how it is refined,
   * and the names of its boundaries.
   */
  struct MeshParameters
  {
    /// Geometry/Source
    enum class Source
    {
      generator,
      file
    };
    Source         source = Source::generator;
    std::string    generator;
    std::string    generator_arguments;
    std::string    mesh_file;
    std::string    boundary_names;
    unsigned int   global_refinement = 0;
    std::string    refinement_region; ///< muParser expression, > 0 refines
    unsigned int   region_steps = 0;
    std::string    refinement_boundaries;
    unsigned int   boundary_steps = 0;
    PipeParameters pipe; ///< Generator = pipe

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads the subsection; the scene sets pipe.with_wall (whether a
    /// component needs a solid region) itself.
    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * Build the mesh described by @p params into @p tria: a deal.II generator
   * by name and arguments (GridGenerator::generate_from_name_and_arguments)
   * or a Gmsh/VTK/UCD file, then global and local refinement. Checks that
   * every boundary id of the mesh has a name and every name an id.
   */
  template <int dim>
  void
  create_mesh(dealii::parallel::distributed::Triangulation<dim> &tria,
              const MeshParameters                              &params,
              const BoundaryNames                               &names,
              const ExpressionConstants                         &constants);
} // namespace valvefsi

#endif
