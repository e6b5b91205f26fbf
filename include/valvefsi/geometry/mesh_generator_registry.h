#ifndef valvefsi_geometry_mesh_generator_registry_h
#define valvefsi_geometry_mesh_generator_registry_h

#include <deal.II/grid/tria.h>

#include <valvefsi/core/input_file.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace valvefsi
{
  struct MeshParameters;

  /**
   * One of ValveFSI's own mesh generators (Geometry/Generator), registered
   * from its .cc file by a static MeshGeneratorRegistration object: a new
   * generator is one registration, and every other name goes to deal.II's
   * GridGenerator::generate_from_name_and_arguments.
   */
  struct MeshGeneratorEntry
  {
    /// becomes part of the documentation of Geometry/Generator
    std::string description;
    /// the Boundary names the generator's mesh gets when Geometry/Boundary
    /// names is empty
    std::string default_boundary_names;
    /// true: some of the default names stand for surfaces that only one
    /// variant of the mesh has (e.g. with or without a solid region), so a
    /// name without a boundary id is not an error
    bool optional_surfaces = false;
    std::function<void(dealii::Triangulation<2> &, const MeshParameters &)>
      create_2d;
    std::function<void(dealii::Triangulation<3> &, const MeshParameters &)>
      create_3d;
  };

  class MeshGeneratorRegistry
  {
  public:
    static MeshGeneratorRegistry &
    instance();

    void
    add(const std::string &name, const MeshGeneratorEntry &entry);

    /// nullptr: not one of ValveFSI's generators
    const MeshGeneratorEntry *
    find(const std::string &name) const;

    /// "'name': description" for every entry
    std::string
    documentation() const;

  private:
    std::map<std::string, MeshGeneratorEntry> entries;
  };

  /// Registers a generator at load time (a static object in its .cc file).
  struct MeshGeneratorRegistration
  {
    MeshGeneratorRegistration(const std::string        &name,
                              const MeshGeneratorEntry &entry)
    {
      MeshGeneratorRegistry::instance().add(name, entry);
    }
  };

  /// Parse the names in a Geometry/Boundary names list without checking.
  std::vector<std::string>
  boundary_names_in(const std::string &list);

  /**
   * The boundary names a ValveFSI generator gives its mesh when
   * Geometry/Boundary names is empty ('pipe': "inflow:0, outflow:1, wall:2"),
   * or "" for other generators.
   */
  std::string
  default_boundary_names(const std::string &generator);

  /// Geometry/Boundary names as given, or the generator's default.
  std::string
  boundary_names_or_default(const std::string &names,
                            const std::string &generator);

  /**
   * The names for which a component declares its per-boundary subsections:
   * those of @p names (or of the generator's default), or the placeholder
   * "<boundary name>" for the parameter documentation when there are none.
   */
  std::vector<std::string>
  names_to_declare(const std::string &names, const std::string &generator);

  /// names_to_declare() of the scene's Geometry/Boundary names and
  /// Geometry/Generator as given in @p input (before the parameters exist).
  std::vector<std::string>
  names_to_declare(const InputFile &input);
} // namespace valvefsi

#endif
