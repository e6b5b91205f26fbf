#ifndef valvefsi_core_point_list_h
#define valvefsi_core_point_list_h

#include <deal.II/base/point.h>

#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * Parse the coordinates "x, y(, z)" of one point given in entry @p entry
   * of subsection @p section. Exactly dim numbers separated by ',' are
   * accepted; anything else is an InputError that names the section, the
   * entry and the offending text.
   */
  template <int dim>
  dealii::Point<dim>
  parse_point(const std::string &text,
              const std::string &section,
              const std::string &entry);

  /**
   * One item of a named point list: a name and its points (one point, or
   * several, e.g. the two points of a pressure difference).
   */
  template <int dim>
  struct NamedPoints
  {
    std::string                     name;
    std::vector<dealii::Point<dim>> points;
  };

  /**
   * Parse a named point list such as "A: 0.6, 0.2; B: 0.15, 0.2" (the
   * entries 'Displacement points' of the wall, 'Pressure points' and
   * 'Velocity points' of the fluid's functionals). Items are separated by
   * ';' (empty items are skipped), each item is "name: points" and its
   * points are separated by '|', exactly @p points_per_item of them (so
   * "dp: xA, yA | xB, yB" with two points per item).
   *
   * With a non-empty @p default_name_prefix the name is optional: items
   * without one are called prefix + 1, prefix + 2, ... (counting the
   * unnamed items only). With an empty prefix every item must be named.
   *
   * Every problem (a missing or empty name, a name used twice, the wrong
   * number of points or coordinates, a coordinate that is not a number)
   * is an InputError naming @p section and @p entry and quoting the item.
   */
  template <int dim>
  std::vector<NamedPoints<dim>>
  parse_point_list(const std::string &text,
                   const std::string &section,
                   const std::string &entry,
                   const unsigned int points_per_item     = 1,
                   const std::string &default_name_prefix = "");
} // namespace valvefsi

#endif
