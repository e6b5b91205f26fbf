#ifndef valvefsi_geometry_mesh_factory_h
#define valvefsi_geometry_mesh_factory_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria_base.h>

#include <valvefsi/core/boundary_names.h>
#include <valvefsi/core/expression.h>
#include <valvefsi/geometry/pipe_generator.h>

#include <memory>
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
    Source source = Source::generator;
    /// Geometry/Triangulation
    enum class Kind
    {
      distributed,      ///< p4est forest: every rank holds the coarse mesh
      fully_distributed ///< each rank holds its cells and one ghost layer
    };
    Kind kind = Kind::distributed;
    /// Geometry/Partitioner (fully distributed only)
    enum class Partitioner
    {
      z_order,
      metis
    };
    Partitioner    partitioner = Partitioner::z_order;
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
   * by name and arguments (GridGenerator::generate_from_name_and_arguments),
   * one of ValveFSI's generators, or a Gmsh/VTK/UCD file, then global and
   * local refinement. Checks that every boundary id of the mesh has a name
   * and every name an id. @p tria may be serial or a p4est forest.
   */
  template <int dim>
  void
  build_mesh(dealii::Triangulation<dim> &tria,
             const MeshParameters       &params,
             const BoundaryNames        &names,
             const ExpressionConstants  &constants);

  /**
   * The scene's distributed mesh (Geometry/Triangulation):
   * - distributed: a p4est forest whose coarse mesh (the generated or read
   *   mesh) every rank holds, refined in parallel;
   * - fully distributed: rank 0 alone builds and refines the mesh
   *   (build_mesh), partitions it (Geometry/Partitioner) and sends every rank
   *   its cells and one layer of ghost cells; no rank keeps the whole mesh.
   *   Meshes from file only (their manifolds are flat, so nothing else needs
   *   to be sent).
   * An input error on rank 0 is raised on every rank.
   */
  template <int dim>
  std::unique_ptr<dealii::parallel::DistributedTriangulationBase<dim>>
  create_mesh(const MPI_Comm             comm,
              const MeshParameters      &params,
              const BoundaryNames       &names,
              const ExpressionConstants &constants);
} // namespace valvefsi

#endif
