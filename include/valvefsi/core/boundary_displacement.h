#ifndef valvefsi_core_boundary_displacement_h
#define valvefsi_core_boundary_displacement_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>

#include <valvefsi/core/boundary_names.h>
#include <valvefsi/core/expression.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * The condition of a displacement field (the wall's, the mesh motion's) on
   * one named boundary: the subsection "<...>/Boundary conditions/<name>"
   * with the entries Type, Displacement and (where tractions are offered)
   * Traction. The type is an enum; the strings of the .prm are translated
   * once, in parse_parameters().
   */
  struct BoundaryDisplacementParameters
  {
    enum class Type
    {
      fixed,        ///< d = 0
      displacement, ///< d = Displacement (a moving boundary)
      slide,        ///< d.n = 0, free in the tangential directions
      free,         ///< zero traction
      traction      ///< the dead load Traction per unit reference area
    };

    /**
     * What a component offers and documents: the types in the order of
     * the Selection pattern, the default, and the documentation of the
     * entries. An empty traction_documentation means that the component
     * has no Traction entry (and Type = traction must not be offered).
     */
    struct Choices
    {
      std::vector<Type> types;
      Type              default_type = Type::fixed;
      std::string       type_documentation;
      std::string       displacement_documentation;
      std::string       traction_documentation;
    };

    Type        type = Type::fixed;
    std::string displacement; ///< expression text (Type = displacement)
    std::string traction;     ///< expression text (Type = traction)

    /// The word of @p type in the .prm ("fixed", "slide", ...).
    static std::string
    type_name(const Type type);

    /**
     * Declare the subsection "Boundary conditions" with one subsection per
     * boundary in @p boundary_names (inside the current subsection of
     * @p prm); expressions default to zero with @p dim components.
     */
    static void
    declare_boundary_subsections(dealii::ParameterHandler       &prm,
                                 const std::vector<std::string> &boundary_names,
                                 const Choices                  &choices,
                                 const unsigned int              dim);

    /// Read what declare_boundary_subsections() declared, by boundary name.
    static std::map<std::string, BoundaryDisplacementParameters>
    parse_boundary_subsections(dealii::ParameterHandler &prm,
                               const BoundaryNames      &names,
                               const Choices            &choices);
  };



  /**
   * The boundary conditions of BoundaryDisplacementParameters resolved to
   * boundary ids, with their expressions compiled (and so checked, errors
   * naming "<section>/Boundary conditions/<name>" and the entry).
   */
  template <int dim>
  struct BoundaryDisplacementData
  {
    /// d = data: Type = fixed (zero) and Type = displacement
    std::map<dealii::types::boundary_id, std::unique_ptr<Expression<dim>>>
      displacement;
    /// Type = displacement alone (the boundaries that move)
    std::set<dealii::types::boundary_id> moving;
    /// Type = slide
    std::set<dealii::types::boundary_id> slide;
    /// Type = traction: dead-load tractions
    std::map<dealii::types::boundary_id, std::unique_ptr<Expression<dim>>>
      traction;

    /**
     * Fill the maps from @p boundaries (by name, from
     * BoundaryDisplacementParameters::parse_boundary_subsections()) of the
     * subsection @p section.
     */
    void
    resolve(
      const std::map<std::string, BoundaryDisplacementParameters> &boundaries,
      const std::string                                           &section,
      const BoundaryNames                                         &names,
      const ExpressionConstants                                   &constants);
  };
} // namespace valvefsi

#endif
