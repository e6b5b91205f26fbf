#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <valvefsi/geometry/mesh_generator_registry.h>

namespace valvefsi
{
  MeshGeneratorRegistry &
  MeshGeneratorRegistry::instance()
  {
    static MeshGeneratorRegistry registry;
    return registry;
  }



  void
  MeshGeneratorRegistry::add(const std::string        &name,
                             const MeshGeneratorEntry &entry)
  {
    Assert(entries.find(name) == entries.end(),
           dealii::ExcMessage("The mesh generator <" + name +
                              "> was registered twice."));
    entries[name] = entry;
  }



  const MeshGeneratorEntry *
  MeshGeneratorRegistry::find(const std::string &name) const
  {
    const auto it = entries.find(name);
    return it == entries.end() ? nullptr : &it->second;
  }



  std::string
  MeshGeneratorRegistry::documentation() const
  {
    std::string out;
    for (const auto &e : entries)
      out += (out.empty() ? "'" : "; '") + e.first + "' (" +
             e.second.description + ")";
    return out;
  }



  std::vector<std::string>
  boundary_names_in(const std::string &list)
  {
    std::vector<std::string> out;
    for (const auto &item : dealii::Utilities::split_string_list(list, ','))
      {
        const auto colon = item.find(':');
        const auto name  = dealii::Utilities::trim(item.substr(0, colon));
        if (!name.empty())
          out.push_back(name);
      }
    return out;
  }



  std::string
  default_boundary_names(const std::string &generator)
  {
    const auto *entry = MeshGeneratorRegistry::instance().find(
      dealii::Utilities::trim(generator));
    return entry != nullptr ? entry->default_boundary_names : std::string();
  }



  std::string
  boundary_names_or_default(const std::string &names,
                            const std::string &generator)
  {
    return dealii::Utilities::trim(names).empty() ?
             default_boundary_names(generator) :
             names;
  }



  std::vector<std::string>
  names_to_declare(const std::string &names, const std::string &generator)
  {
    auto out = boundary_names_in(boundary_names_or_default(names, generator));
    if (out.empty())
      out.push_back("<boundary name>");
    return out;
  }



  std::vector<std::string>
  names_to_declare(const InputFile &input)
  {
    return names_to_declare(input.lookup("Geometry/Boundary names", ""),
                            input.lookup("Geometry/Generator", ""));
  }
} // namespace valvefsi
