#include <deal.II/base/utilities.h>

#include <valvefsi/core/boundary_names.h>
#include <valvefsi/core/input_error.h>

namespace valvefsi
{
  BoundaryNames::BoundaryNames(const std::string &list,
                               const std::string &section,
                               const std::string &entry)
  {
    for (const auto &item : dealii::Utilities::split_string_list(list, ','))
      {
        const auto colon = item.find(':');
        check_input(colon != std::string::npos,
                    section,
                    entry,
                    "expected 'name:id [id ...]' entries separated by "
                    "commas, but found '" +
                      item + "'.");
        const std::string name = dealii::Utilities::trim(item.substr(0, colon));
        check_input(!name.empty() &&
                      name.find_first_of(" \t/;") == std::string::npos,
                    section,
                    entry,
                    "the boundary name '" + name +
                      "' must be one word without '/', ';' or blanks.");
        check_input(by_name.find(name) == by_name.end(),
                    section,
                    entry,
                    "the boundary name '" + name + "' is given twice.");
        const auto ids = dealii::Utilities::split_string_list(
          dealii::Utilities::trim(item.substr(colon + 1)), ' ');
        check_input(!ids.empty(),
                    section,
                    entry,
                    "the boundary '" + name + "' has no id.");
        for (const auto &id_text : ids)
          {
            if (id_text.empty())
              continue;
            int id = -1;
            try
              {
                std::size_t pos = 0;
                id              = std::stoi(id_text, &pos);
                if (pos != id_text.size())
                  id = -1;
              }
            catch (const std::logic_error &)
              {}
            check_input(id >= 0 && id < 255,
                        section,
                        entry,
                        "the id '" + id_text + "' of boundary '" + name +
                          "' is not an integer in [0, 254].");
            for (const auto &other : by_name)
              check_input(other.second.count(id) == 0,
                          section,
                          entry,
                          "the boundary id " + id_text + " is given to both '" +
                            other.first + "' and '" + name + "'.");
            by_name[name].insert(static_cast<dealii::types::boundary_id>(id));
          }
        ordered.push_back(name);
      }
  }



  const std::vector<std::string> &
  BoundaryNames::names() const
  {
    return ordered;
  }



  bool
  BoundaryNames::has(const std::string &name) const
  {
    return by_name.find(name) != by_name.end();
  }



  const std::set<dealii::types::boundary_id> &
  BoundaryNames::ids(const std::string &name,
                     const std::string &section,
                     const std::string &entry) const
  {
    const auto it = by_name.find(name);
    if (it == by_name.end())
      {
        std::string known;
        for (const auto &n : ordered)
          known += (known.empty() ? "" : ", ") + n;
        throw InputError(section,
                         entry,
                         "unknown boundary name '" + name +
                           "'; the boundaries of this scene are: " + known +
                           " (see Geometry/Boundary names).");
      }
    return it->second;
  }



  std::set<dealii::types::boundary_id>
  BoundaryNames::ids_of_list(const std::string &list,
                             const std::string &section,
                             const std::string &entry) const
  {
    std::set<dealii::types::boundary_id> out;
    for (const auto &name : dealii::Utilities::split_string_list(list, ','))
      {
        const auto &i = ids(name, section, entry);
        out.insert(i.begin(), i.end());
      }
    return out;
  }



  std::string
  BoundaryNames::name_of(const dealii::types::boundary_id id) const
  {
    for (const auto &e : by_name)
      if (e.second.count(id))
        return e.first;
    return "";
  }



  std::set<dealii::types::boundary_id>
  BoundaryNames::all_ids() const
  {
    std::set<dealii::types::boundary_id> out;
    for (const auto &e : by_name)
      out.insert(e.second.begin(), e.second.end());
    return out;
  }
} // namespace valvefsi
