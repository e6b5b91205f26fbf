#ifndef valvefsi_geometry_boundary_names_h
#define valvefsi_geometry_boundary_names_h

#include <deal.II/base/types.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * The map between the boundary names a scene uses and the boundary ids of
   * its mesh, given as "inflow:0, outflow:1, walls:3 4" (one name may stand
   * for several ids). Every parameter that refers to a boundary takes a
   * name; unknown names are input errors that list the known ones.
   */
  class BoundaryNames
  {
  public:
    BoundaryNames() = default;

    /// Parse the list; errors name @p section / @p entry.
    BoundaryNames(const std::string &list,
                  const std::string &section,
                  const std::string &entry);

    /// Names in the order given.
    const std::vector<std::string> &
    names() const;

    bool
    has(const std::string &name) const;

    /// The ids of @p name; throws InputError naming @p section / @p entry.
    const std::set<dealii::types::boundary_id> &
    ids(const std::string &name,
        const std::string &section,
        const std::string &entry) const;

    /// Ids of a comma-separated list of names.
    std::set<dealii::types::boundary_id>
    ids_of_list(const std::string &list,
                const std::string &section,
                const std::string &entry) const;

    /// The name of boundary id @p id ("" if unnamed).
    std::string
    name_of(const dealii::types::boundary_id id) const;

    /// All ids that have a name.
    std::set<dealii::types::boundary_id>
    all_ids() const;

  private:
    std::vector<std::string>                                    ordered;
    std::map<std::string, std::set<dealii::types::boundary_id>> by_name;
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
} // namespace valvefsi

#endif
