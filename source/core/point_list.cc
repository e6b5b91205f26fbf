#include <deal.II/base/utilities.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/core/point_list.h>

#include <cmath>
#include <set>

namespace valvefsi
{
  namespace
  {
    /// The usage hint of error messages: "x, y" or "x, y, z".
    std::string
    coordinates_hint(const unsigned int dim)
    {
      return dim == 1 ? "x" : dim == 2 ? "x, y" : "x, y, z";
    }
  } // namespace



  template <int dim>
  dealii::Point<dim>
  parse_point(const std::string &text,
              const std::string &section,
              const std::string &entry)
  {
    const auto parts = dealii::Utilities::split_string_list(text, ',');
    check_input(parts.size() == dim,
                section,
                entry,
                "expected " + std::to_string(dim) +
                  " coordinates separated by ',' ('" + coordinates_hint(dim) +
                  "') but found '" + dealii::Utilities::trim(text) + "'.");
    dealii::Point<dim> p;
    for (unsigned int d = 0; d < dim; ++d)
      {
        // std::stod accepts a number followed by anything ("1.5abc"): the
        // whole coordinate must have been read.
        bool        ok  = false;
        std::size_t end = 0;
        try
          {
            p[d] = std::stod(parts[d], &end);
            ok   = end == parts[d].size() && std::isfinite(p[d]);
          }
        catch (const std::exception &)
          {}
        check_input(ok,
                    section,
                    entry,
                    "'" + parts[d] + "' in '" + dealii::Utilities::trim(text) +
                      "' is not a number.");
      }
    return p;
  }



  template <int dim>
  std::vector<NamedPoints<dim>>
  parse_point_list(const std::string &text,
                   const std::string &section,
                   const std::string &entry,
                   const unsigned int points_per_item,
                   const std::string &default_name_prefix)
  {
    Assert(points_per_item > 0, dealii::ExcInternalError());
    const std::string usage =
      "'name: " + coordinates_hint(dim) + "'" +
      (points_per_item > 1 ? " with " + std::to_string(points_per_item) +
                               " points separated by '|'" :
                             std::string());
    std::vector<NamedPoints<dim>> result;
    std::set<std::string>         names;
    unsigned int                  n_unnamed = 0;
    for (const auto &item : dealii::Utilities::split_string_list(text, ';'))
      {
        if (item.empty())
          continue;
        NamedPoints<dim> np;
        std::string      coordinates = item;
        const auto       colon       = item.find(':');
        if (colon != std::string::npos)
          {
            np.name     = dealii::Utilities::trim(item.substr(0, colon));
            coordinates = item.substr(colon + 1);
            check_input(!np.name.empty(),
                        section,
                        entry,
                        "expected a name before ':' in '" + item + "'.");
          }
        else
          {
            check_input(!default_name_prefix.empty(),
                        section,
                        entry,
                        "expected " + usage + " but found '" + item + "'.");
            np.name = default_name_prefix + std::to_string(++n_unnamed);
          }
        check_input(names.insert(np.name).second,
                    section,
                    entry,
                    "the name '" + np.name +
                      "' is given to two points (each names a column).");

        const auto parts =
          dealii::Utilities::split_string_list(coordinates, '|');
        check_input(parts.size() == points_per_item,
                    section,
                    entry,
                    points_per_item == 1 ?
                      "expected one point in '" + item + "'." :
                      "expected " + std::to_string(points_per_item) +
                        " points separated by '|' in '" + item + "'.");
        for (const auto &p : parts)
          {
            const auto n_coordinates =
              dealii::Utilities::split_string_list(p, ',').size();
            check_input(n_coordinates == dim,
                        section,
                        entry,
                        "the point '" + np.name + "' needs " +
                          std::to_string(dim) + " coordinates ('" +
                          coordinates_hint(dim) + "') but has " +
                          std::to_string(n_coordinates) + " in '" + item +
                          "'.");
            np.points.push_back(parse_point<dim>(p, section, entry));
          }
        result.push_back(np);
      }
    return result;
  }



  template dealii::Point<1>
  parse_point<1>(const std::string &, const std::string &, const std::string &);
  template dealii::Point<2>
  parse_point<2>(const std::string &, const std::string &, const std::string &);
  template dealii::Point<3>
  parse_point<3>(const std::string &, const std::string &, const std::string &);
  template std::vector<NamedPoints<2>>
  parse_point_list<2>(const std::string &,
                      const std::string &,
                      const std::string &,
                      const unsigned int,
                      const std::string &);
  template std::vector<NamedPoints<3>>
  parse_point_list<3>(const std::string &,
                      const std::string &,
                      const std::string &,
                      const unsigned int,
                      const std::string &);
} // namespace valvefsi
