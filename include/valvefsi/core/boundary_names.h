#ifndef valvefsi_core_boundary_names_h
#define valvefsi_core_boundary_names_h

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

} // namespace valvefsi

#endif
