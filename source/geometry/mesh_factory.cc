#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/core/input_file.h>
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
      prm.declare_entry(
        "Triangulation",
        "distributed",
        Selection("distributed|fully distributed"),
        "How the mesh is distributed over the MPI ranks. 'distributed': a "
        "p4est forest; every rank holds the whole generated or read mesh as "
        "its coarse mesh and refines its own part. 'fully distributed': "
        "rank 0 alone reads and refines the mesh (Source = file only), "
        "partitions it (Partitioner) and sends every rank its cells and one "
        "layer of ghost cells, so that no rank keeps the whole mesh; for "
        "large meshes from file. Both give the same mesh; results agree to "
        "the solver tolerance.");
      prm.declare_entry(
        "Partitioner",
        "z-order",
        Selection("z-order|metis"),
        "Triangulation = fully distributed: how the cells are split among "
        "the ranks. 'z-order': along the space-filling curve of the coarse "
        "cells, as p4est does (sibling cells stay together); 'metis': a "
        "graph partition of the active cells, fewer cut faces for "
        "unstructured meshes.");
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
    source = prm.get("Source") == "file" ? Source::file : Source::generator;
    kind   = prm.get("Triangulation") == "fully distributed" ?
               Kind::fully_distributed :
               Kind::distributed;
    partitioner = prm.get("Partitioner") == "metis" ? Partitioner::metis :
                                                      Partitioner::z_order;
    generator   = prm.get("Generator");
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
    check_input(kind != Kind::fully_distributed || source == Source::file,
                "Geometry",
                "Triangulation",
                "'fully distributed' reads its mesh from a file (Source = "
                "file): a generator's curved manifolds are not sent to the "
                "other ranks. Use 'distributed' for generated meshes.");
  }



  namespace
  {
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
  build_mesh(dealii::Triangulation<dim> &tria,
             const MeshParameters       &params,
             const BoundaryNames        &names,
             const ExpressionConstants  &constants)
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



  namespace
  {
    /// rank 0 builds the serial mesh; its input error is raised everywhere
    template <int dim>
    std::unique_ptr<dealii::Triangulation<dim>>
    build_on_root(const MPI_Comm             comm,
                  const MeshParameters      &params,
                  const BoundaryNames       &names,
                  const ExpressionConstants &constants)
    {
      // (p4est balances across vertices; the serial mesh does the same, so
      // both paths refine to the same cells)
      std::unique_ptr<dealii::Triangulation<dim>> serial;
      std::string                                 error;
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        try
          {
            serial = std::make_unique<dealii::Triangulation<dim>>(
              dealii::Triangulation<dim>::limit_level_difference_at_vertices);
            build_mesh(*serial, params, names, constants);
          }
        catch (const std::exception &e)
          {
            error = e.what();
            if (error.empty())
              error = "Geometry: the mesh could not be built.";
          }
      error = dealii::Utilities::MPI::broadcast(comm, error, 0);
      if (!error.empty())
        throw InputError(error);
      return serial;
    }
  } // namespace



  template <int dim>
  std::unique_ptr<dealii::parallel::DistributedTriangulationBase<dim>>
  create_mesh(const MPI_Comm             comm,
              const MeshParameters      &params,
              const BoundaryNames       &names,
              const ExpressionConstants &constants)
  {
    if (params.kind == MeshParameters::Kind::distributed)
      {
        auto tria =
          std::make_unique<dealii::parallel::distributed::Triangulation<dim>>(
            comm);
        build_mesh(*tria, params, names, constants);
        return tria;
      }

    auto serial = build_on_root<dim>(comm, params, names, constants);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const auto         partitioner = params.partitioner;
    // one group of all ranks: only rank 0 calls the two functions
    const auto description = dealii::TriangulationDescription::Utilities::
      create_description_from_triangulation_in_groups<dim, dim>(
        [&serial](dealii::Triangulation<dim> &tria) {
          tria = std::move(*serial);
          serial.reset();
        },
        [partitioner](dealii::Triangulation<dim> &tria,
                      const MPI_Comm              group,
                      const unsigned int) {
          const unsigned int n = dealii::Utilities::MPI::n_mpi_processes(group);
          if (partitioner == MeshParameters::Partitioner::metis && n > 1)
            dealii::GridTools::partition_triangulation(n, tria);
          else
            dealii::GridTools::partition_triangulation_zorder(n, tria);
        },
        comm,
        n_ranks,
        dealii::Triangulation<dim>::limit_level_difference_at_vertices);
    auto tria =
      std::make_unique<dealii::parallel::fullydistributed::Triangulation<dim>>(
        comm);
    tria->create_triangulation(description);
    return tria;
  }



  template void
  build_mesh<2>(dealii::Triangulation<2> &,
                const MeshParameters &,
                const BoundaryNames &,
                const ExpressionConstants &);
  template void
  build_mesh<3>(dealii::Triangulation<3> &,
                const MeshParameters &,
                const BoundaryNames &,
                const ExpressionConstants &);
  template std::unique_ptr<dealii::parallel::DistributedTriangulationBase<2>>
  create_mesh<2>(const MPI_Comm,
                 const MeshParameters &,
                 const BoundaryNames &,
                 const ExpressionConstants &);
  template std::unique_ptr<dealii::parallel::DistributedTriangulationBase<3>>
  create_mesh<3>(const MPI_Comm,
                 const MeshParameters &,
                 const BoundaryNames &,
                 const ExpressionConstants &);
} // namespace valvefsi
