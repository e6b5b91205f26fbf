#include <deal.II/base/exceptions.h>

#include <valvefsi/core/boundary_displacement.h>

#include <algorithm>

namespace valvefsi
{
  namespace
  {
    using Type = BoundaryDisplacementParameters::Type;

    const std::vector<Type> &
    all_types()
    {
      static const std::vector<Type> types = {Type::fixed,
                                              Type::displacement,
                                              Type::slide,
                                              Type::free,
                                              Type::traction};
      return types;
    }
  } // namespace



  std::string
  BoundaryDisplacementParameters::type_name(const Type type)
  {
    switch (type)
      {
        case Type::fixed:
          return "fixed";
        case Type::displacement:
          return "displacement";
        case Type::slide:
          return "slide";
        case Type::free:
          return "free";
        case Type::traction:
          return "traction";
      }
    Assert(false, dealii::ExcInternalError());
    return "";
  }



  void
  BoundaryDisplacementParameters::declare_boundary_subsections(
    dealii::ParameterHandler       &prm,
    const std::vector<std::string> &boundary_names,
    const Choices                  &choices,
    const unsigned int              dim)
  {
    Assert(std::find(choices.types.begin(),
                     choices.types.end(),
                     choices.default_type) != choices.types.end(),
           dealii::ExcMessage("The default type must be one of the choices."));
    Assert(!choices.traction_documentation.empty() ||
             std::find(choices.types.begin(),
                       choices.types.end(),
                       Type::traction) == choices.types.end(),
           dealii::ExcMessage("Type = traction needs a Traction entry."));
    std::string pattern;
    for (const auto t : choices.types)
      pattern += (pattern.empty() ? "" : "|") + type_name(t);

    prm.enter_subsection("Boundary conditions");
    for (const auto &name : boundary_names)
      {
        prm.enter_subsection(name);
        prm.declare_entry("Type",
                          type_name(choices.default_type),
                          dealii::Patterns::Selection(pattern),
                          choices.type_documentation);
        prm.declare_entry("Displacement",
                          zero_expression(dim),
                          dealii::Patterns::Anything(),
                          choices.displacement_documentation);
        if (!choices.traction_documentation.empty())
          prm.declare_entry("Traction",
                            zero_expression(dim),
                            dealii::Patterns::Anything(),
                            choices.traction_documentation);
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }



  std::map<std::string, BoundaryDisplacementParameters>
  BoundaryDisplacementParameters::parse_boundary_subsections(
    dealii::ParameterHandler &prm,
    const BoundaryNames      &names,
    const Choices            &choices)
  {
    std::map<std::string, BoundaryDisplacementParameters> result;
    prm.enter_subsection("Boundary conditions");
    for (const auto &name : names.names())
      {
        prm.enter_subsection(name);
        BoundaryDisplacementParameters b;
        // (the Selection pattern has admitted only the words of type_name)
        const std::string word  = prm.get("Type");
        bool              found = false;
        for (const auto t : all_types())
          if (type_name(t) == word)
            {
              b.type = t;
              found  = true;
            }
        Assert(found, dealii::ExcInternalError());
        (void)found;
        b.displacement = prm.get("Displacement");
        if (!choices.traction_documentation.empty())
          b.traction = prm.get("Traction");
        result[name] = b;
        prm.leave_subsection();
      }
    prm.leave_subsection();
    return result;
  }



  template <int dim>
  void
  BoundaryDisplacementData<dim>::resolve(
    const std::map<std::string, BoundaryDisplacementParameters> &boundaries,
    const std::string                                           &section,
    const BoundaryNames                                         &names,
    const ExpressionConstants                                   &constants)
  {
    for (const auto &b : boundaries)
      {
        const std::string bsection =
          section + "/Boundary conditions/" + b.first;
        const auto expression = [&](const std::string &text,
                                    const std::string &entry) {
          return std::make_unique<Expression<dim>>(
            text, dim, constants, bsection, entry);
        };
        for (const auto id : names.ids(b.first, bsection, "Type"))
          switch (b.second.type)
            {
              case Type::fixed:
                displacement[id] =
                  expression(zero_expression(dim), "Displacement");
                break;
              case Type::displacement:
                displacement[id] =
                  expression(b.second.displacement, "Displacement");
                moving.insert(id);
                break;
              case Type::slide:
                slide.insert(id);
                break;
              case Type::traction:
                traction[id] = expression(b.second.traction, "Traction");
                break;
              case Type::free:
                break;
            }
      }
  }



  template struct BoundaryDisplacementData<2>;
  template struct BoundaryDisplacementData<3>;
} // namespace valvefsi
