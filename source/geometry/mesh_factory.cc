#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/geometry/mesh_factory.h>
#include <valvefsi/geometry/mesh_generator_registry.h>

#include <algorithm>
#include <fstream>

namespace valvefsi
{
  void
  MeshParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;
    prm.enter_subsection("Geometry");
    {
      prm.declare_entry(
        "Source",
        "generator",
        Selection("generator|file"),
        "Where the mesh comes from: 'generator' calls a deal.II "
        "GridGenerator function by name (Generator, Generator arguments); "
        "'file' reads Mesh file (Gmsh .msh, VTK .vtk, UCD .ucd/.inp).");
      prm.declare_entry(
        "Generator",
        "hyper_cube",
        Anything(),
        "Name of a deal.II GridGenerator function, e.g. hyper_cube, "
        "hyper_rectangle, subdivided_hyper_rectangle, channel_with_cylinder, "
        "hyper_ball, cylinder (any name accepted by "
        "GridGenerator::generate_from_name_and_arguments), or one of "
        "ValveFSI's generators (their boundaries are named so when Boundary "
        "names is empty; Generator arguments are ignored): " +
          MeshGeneratorRegistry::instance().documentation() + ".");
      prm.declare_entry(
        "Generator arguments",
        "0: 1: true",
        Anything(),
        "Arguments of the generator, separated by ':'; the coordinates of a "
        "point are separated by ','. Example for channel_with_cylinder: "
        "'0.03: 2: 2.0: true' (shell width, shells, skewness, colorize).");
      prm.declare_entry("Mesh file",
                        "",
                        Anything(),
                        "Mesh file for Source = file. A relative path is "
                        "relative to the directory of the parameter file (or, "
                        "if no such file is there, to the working directory).");
      prm.declare_entry(
        "Boundary names",
        "",
        Anything(),
        "Names of the boundaries and the mesh boundary ids they stand for: "
        "'inflow:0, outflow:1, walls:2 3'. Every boundary id of the mesh "
        "must be named; boundary conditions and functionals refer to "
        "these names.");
      prm.declare_entry("Global refinement",
                        "0",
                        Integer(0, 20),
                        "Number of global refinements of the initial mesh.");
      prm.enter_subsection("Local refinement");
      {
        prm.declare_entry(
          "Region",
          "",
          Anything(),
          "A muParser expression of x, y (, z): in refinement cycle s = 0, "
          "1, ..., Region steps - 1, the cells whose centre gives a value > s "
          "are refined, so an indicator (0 or 1) refines its region once and "
          "a sum of nested indicators refines the inner ones more often "
          "(e.g. band + layer with Region steps = 2). Empty: none.");
        prm.declare_entry("Region steps",
                          "0",
                          Integer(0, 20),
                          "Refinement cycles of Region.");
        prm.declare_entry(
          "Boundaries",
          "",
          Anything(),
          "Comma-separated boundary names; cells with a face on them are "
          "refined Boundary steps times (after Region).");
        prm.declare_entry("Boundary steps",
                          "0",
                          Integer(0, 20),
                          "Refinement cycles near Boundaries.");
      }
      prm.leave_subsection();
    }
    prm.leave_subsection();
    PipeParameters::declare_parameters(prm);
  }



  void
  MeshParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Geometry");
    source    = prm.get("Source") == "file" ? Source::file : Source::generator;
    generator = prm.get("Generator");
    generator_arguments = prm.get("Generator arguments");
    mesh_file           = prm.get("Mesh file");
    boundary_names      = prm.get("Boundary names");
    global_refinement   = prm.get_integer("Global refinement");
    prm.enter_subsection("Local refinement");
    refinement_region     = prm.get("Region");
    region_steps          = prm.get_integer("Region steps");
    refinement_boundaries = prm.get("Boundaries");
    boundary_steps        = prm.get_integer("Boundary steps");
    prm.leave_subsection();
    prm.leave_subsection();
    pipe.parse_parameters(prm);
    if (source == Source::generator)
      boundary_names = boundary_names_or_default(boundary_names, generator);
    check_input(source != Source::file || !mesh_file.empty(),
                "Geometry",
                "Mesh file",
                "Source = file needs a Mesh file.");
  }



  namespace
  {
    bool
    ends_with(const std::string &s, const std::string &suffix)
    {
      return s.size() >= suffix.size() &&
             s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
    }

    template <int dim>
    void
    read_mesh_file(dealii::Triangulation<dim> &tria, const std::string &file)
    {
      std::ifstream in(file);
      check_input(static_cast<bool>(in),
                  "Geometry",
                  "Mesh file",
                  "cannot open the mesh file '" + file + "'.");
      dealii::GridIn<dim> grid_in;
      grid_in.attach_triangulation(tria);
      try
        {
          if (ends_with(file, ".msh"))
            grid_in.read_msh(in);
          else if (ends_with(file, ".vtk"))
            grid_in.read_vtk(in);
          else if (ends_with(file, ".ucd") || ends_with(file, ".inp"))
            grid_in.read_ucd(in);
          else
            throw InputError("Geometry",
                             "Mesh file",
                             "the mesh file '" + file +
                               "' has an unknown extension (use .msh, .vtk, "
                               ".ucd or .inp).");
        }
      catch (const InputError &)
        {
          throw;
        }
      catch (const std::exception &e)
        {
          throw InputError("Geometry",
                           "Mesh file",
                           "cannot read the mesh file '" + file +
                             "': " + one_line_message(e));
        }
    }
  } // namespace



  template <int dim>
  void
  create_mesh(dealii::parallel::distributed::Triangulation<dim> &tria,
              const MeshParameters                              &params,
              const BoundaryNames                               &names,
              const ExpressionConstants                         &constants)
  {
    const MeshGeneratorEntry *own =
      params.source == MeshParameters::Source::generator ?
        MeshGeneratorRegistry::instance().find(params.generator) :
        nullptr;
    if (own != nullptr)
      {
        if constexpr (dim == 2)
          own->create_2d(tria, params);
        else
          own->create_3d(tria, params);
      }
    else if (params.source == MeshParameters::Source::generator)
      {
        try
          {
            dealii::GridGenerator::generate_from_name_and_arguments(
              tria, params.generator, params.generator_arguments);
          }
        catch (const std::exception &e)
          {
            throw InputError("Geometry",
                             "Generator",
                             "the generator '" + params.generator +
                               "' with arguments '" +
                               params.generator_arguments +
                               "' failed: " + one_line_message(e));
          }
      }
    else
      read_mesh_file(tria, params.mesh_file);

    // Every named id must exist, and every boundary id must be named.
    const auto  mesh_ids  = tria.get_boundary_ids();
    const auto  named_ids = names.all_ids();
    std::string mesh_list;
    for (const auto id : mesh_ids)
      mesh_list += (mesh_list.empty() ? "" : " ") + std::to_string(id);
    // (the artery's default names include the surfaces of both variants:
    // with a wall 'lumen' is interior, without one 'outer' and 'ring' do
    // not exist)
    const bool optional_surfaces = own != nullptr && own->optional_surfaces;
    for (const auto id : named_ids)
      check_input(optional_surfaces ||
                    std::find(mesh_ids.begin(), mesh_ids.end(), id) !=
                      mesh_ids.end(),
                  "Geometry",
                  "Boundary names",
                  "the boundary '" + names.name_of(id) + "' has id " +
                    std::to_string(id) +
                    " but the mesh has no such id (its boundary ids are " +
                    mesh_list + ").");
    for (const auto id : mesh_ids)
      check_input(named_ids.count(id) == 1,
                  "Geometry",
                  "Boundary names",
                  "the mesh has boundary id " + std::to_string(id) +
                    " but no boundary name stands for it (its boundary ids "
                    "are " +
                    mesh_list + ").");

    tria.refine_global(params.global_refinement);

    if (!params.refinement_region.empty() && params.region_steps > 0)
      {
        Expression<dim> region(params.refinement_region,
                               1,
                               constants,
                               "Geometry/Local refinement",
                               "Region");
        for (unsigned int s = 0; s < params.region_steps; ++s)
          {
            for (const auto &cell : tria.active_cell_iterators())
              if (cell->is_locally_owned() &&
                  region.function().value(cell->center()) > s)
                cell->set_refine_flag();
            tria.execute_coarsening_and_refinement();
          }
      }
    if (!params.refinement_boundaries.empty() && params.boundary_steps > 0)
      {
        const auto ids = names.ids_of_list(params.refinement_boundaries,
                                           "Geometry/Local refinement",
                                           "Boundaries");
        for (unsigned int s = 0; s < params.boundary_steps; ++s)
          {
            for (const auto &cell : tria.active_cell_iterators())
              if (cell->is_locally_owned())
                for (const auto &face : cell->face_iterators())
                  if (face->at_boundary() && ids.count(face->boundary_id()))
                    cell->set_refine_flag();
            tria.execute_coarsening_and_refinement();
          }
      }
  }



  template void
  create_mesh<2>(dealii::parallel::distributed::Triangulation<2> &,
                 const MeshParameters &,
                 const BoundaryNames &,
                 const ExpressionConstants &);
  template void
  create_mesh<3>(dealii::parallel::distributed::Triangulation<3> &,
                 const MeshParameters &,
                 const BoundaryNames &,
                 const ExpressionConstants &);
} // namespace valvefsi
