#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/thread_local_storage.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/numerics/vector_tools.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/coupling/dof_map.h>
#include <valvefsi/geometry/mesh_generator_registry.h>
#include <valvefsi/mesh_motion/mesh_motion_component.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace valvefsi
{
  namespace
  {
    void
    check_moving_boundary(const bool has_moving_boundary)
    {
      check_input(has_moving_boundary,
                  "Mesh motion",
                  "Distance exponent",
                  "the distance stiffening needs a moving boundary (a "
                  "conforming wall, or a boundary with Type = displacement), "
                  "and this scene has none.");
    }
  } // namespace



  const BoundaryDisplacementParameters::Choices &
  MeshMotionParameters::boundary_choices()
  {
    using Type = BoundaryDisplacementParameters::Type;
    static const BoundaryDisplacementParameters::Choices choices = {
      {Type::fixed, Type::displacement, Type::slide, Type::free},
      Type::fixed,
      "Mesh-motion condition of this boundary for Method = elastic: "
      "'fixed' (d = 0), 'displacement' (d = Displacement), 'slide' (zero "
      "normal displacement, free in the tangential directions, e.g. "
      "inlet and outlet planes), 'free' (zero traction).",
      "Boundary displacement for Type = displacement: "
      "expression of the undeformed x, y(, z) and t.",
      ""};
    return choices;
  }



  void
  MeshMotionParameters::declare_parameters(dealii::ParameterHandler &prm,
                                           const InputFile          &input,
                                           const unsigned int        dim)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Mesh motion");
    prm.declare_entry(
      "Method",
      "elastic",
      Selection("elastic|prescribed"),
      "'elastic': the mesh displacement solves a fictitious linear-elastic "
      "problem with Jacobian-based stiffening and the data of Boundary "
      "conditions; 'prescribed': the displacement is the field "
      "Displacement (verification).");
    prm.declare_entry(
      "Displacement",
      zero_expression(dim),
      Anything(),
      "Prescribed mesh displacement d(x, t) for Method = prescribed: a "
      "muParser expression per component (';'-separated) of the undeformed "
      "coordinates x, y(, z) and t.");
    prm.declare_entry("Degree",
                      "0",
                      Integer(0, 4),
                      "Polynomial degree of the displacement field and of "
                      "the moving mapping; 0: the degree of the components "
                      "assembled on the moving mesh, i.e. Fluid/Degree (the "
                      "mesh velocity then lives in the fluid's velocity "
                      "space), or 1 without a fluid.");
    prm.declare_entry(
      "Stiffening exponent",
      "1",
      Double(0),
      "chi of the Jacobian-based stiffening (J0/J)^chi of the elastic "
      "problem (Johnson & Tezduyar 1994): small cells become stiffer and "
      "deform less. 0: none.");
    prm.declare_entry(
      "Size exponent",
      "-1",
      Double(-1),
      "With Stiffening Jacobian = current: the stiffening is split into "
      "(J0/J_ref)^chi_size (J_ref/J)^chi, the size of the undeformed cell "
      "and its compression, chi_size being this value and chi the "
      "Stiffening exponent. A smaller chi_size lets large cells take less "
      "of the motion when a mesh has a wide range of cell sizes (nested "
      "local refinement) while compressed cells still stiffen. Negative: "
      "chi_size = chi, i.e. (J0/J)^chi.");
    prm.declare_entry(
      "Distance exponent",
      "0",
      Double(0),
      "q of the distance-based stiffening (d_s / (d + d_s))^q, d the "
      "distance of the undeformed point to the moving boundary (the faces "
      "between fluid and wall cells and the boundaries of Type = "
      "displacement): the cells near the moving boundary move nearly "
      "rigidly with it and the deformation spreads smoothly with the "
      "distance, whatever the cell sizes (unlike the size part of the "
      "Jacobian stiffening, which jumps at every refinement level). It "
      "multiplies the Jacobian stiffening (set Size exponent = 0 for the "
      "compression part alone). 0: none.");
    prm.declare_entry(
      "Distance scale",
      "0",
      Double(0),
      "d_s of the distance-based stiffening (a length): within about d_s of "
      "the moving boundary the stiffness is about constant; beyond, it "
      "falls as (d_s / d)^q. The smaller d_s, the better the cells at the "
      "boundary's corners are protected (with q = 1 the displacement "
      "gradient is no longer singular at a re-entrant corner beyond d_s). "
      "0: the size of the smallest face of the moving boundary.");
    prm.declare_entry(
      "Formulation",
      "total",
      Selection("total|incremental"),
      "'total': the elastic problem is posed once on the undeformed mesh "
      "and the displacement is a function of the boundary position; "
      "'incremental': each step solves for the increment on the mesh at the "
      "start of the step, with the stiffening of the cells as they are "
      "then (compressed cells stiffen; for large motions such as a "
      "swinging flag whose corners would otherwise crush their cells; one "
      "assembly and preconditioner per step). The motion is then "
      "path-dependent and drifts over the periods of a periodic motion.");
    prm.declare_entry(
      "Stiffening Jacobian",
      "undeformed",
      Selection("undeformed|current"),
      "J of the stiffening (J0/J)^chi of the total formulation: of the "
      "undeformed cells (the matrix is assembled once) or of the cells at "
      "the start of each step (reassembled every step): cells stiffen as "
      "they are compressed while the displacement stays the solution of an "
      "elastic problem on the undeformed mesh (periodic for a periodic "
      "motion). The incremental formulation always takes the current J.");
    prm.declare_entry(
      "Stiffening relaxation",
      "1",
      Double(0.01, 1),
      "With Stiffening Jacobian = current (total formulation): the J of "
      "the stiffening is filtered over the steps, J_s <- (1 - w) J_s + w J "
      "with this w; 1: the J at the start of the step. The lag of a "
      "stiffness taken from the previous step can make a strongly "
      "compressed cell alternate between stiff and soft from step to step "
      "(seen at the corners of a swinging flag); w = 0.5 damps that.");
    prm.declare_entry("Poisson ratio",
                      "0.3",
                      Double(-0.99, 0.49),
                      "Poisson ratio of the fictitious elastic material.");
    prm.declare_entry(
      "Minimum Jacobian ratio",
      "0.05",
      Double(0),
      "The run stops (status 'diverged', last good state written) when "
      "some cell's Jacobian determinant falls below this fraction of its "
      "undeformed value, before the cell inverts.");
    prm.declare_entry(
      "Mesh velocity level",
      "alpha_m",
      Selection("alpha_m|alpha_f"),
      "Time level of the mesh velocity in the fluid residual, which is "
      "evaluated on the configuration d_{n+alpha_f}: 'alpha_m' (v_{n+alpha_m}, "
      "second order in time) or 'alpha_f' (v_{n+alpha_f}, first order unless "
      "alpha_m = alpha_f); see doc/design.md.");
    prm.declare_entry(
      "Solver tolerance",
      "auto",
      Anything(),
      "Tolerance of the CG solver of the elastic problem, relative to its "
      "right-hand side: a positive number, or 'auto': the accuracy the "
      "components on the moving mesh need of its positions (the fluid: 1e-2 "
      "times its Nonlinear solver/Relative tolerance, i.e. 1e-10 by "
      "default; 1e-10 without such a component).");
    prm.declare_entry(
      "Projection vectors",
      "8",
      Integer(0, 100),
      "Number of previous solutions of the elastic problem kept to start "
      "each CG solve from the projection of the new solution onto their span "
      "(Fischer 1998); a boundary motion that combines earlier ones needs "
      "no CG iteration. 0: start from zero. With Formulation = incremental or "
      "Stiffening Jacobian = current the matrix changes every step, and only "
      "the coupling passes of one step share the vectors.");
    BoundaryDisplacementParameters::declare_boundary_subsections(
      prm, names_to_declare(input), boundary_choices(), dim);
    prm.leave_subsection();
  }



  void
  MeshMotionParameters::parse_parameters(dealii::ParameterHandler &prm,
                                         const BoundaryNames      &names)
  {
    prm.enter_subsection("Mesh motion");
    method =
      prm.get("Method") == "prescribed" ? Method::prescribed : Method::elastic;
    displacement                = prm.get("Displacement");
    degree                      = prm.get_integer("Degree");
    elastic.stiffening_exponent = prm.get_double("Stiffening exponent");
    elastic.size_exponent       = prm.get_double("Size exponent");
    elastic.poisson_ratio       = prm.get_double("Poisson ratio");
    elastic.incremental         = prm.get("Formulation") == "incremental";
    elastic.relaxation          = prm.get_double("Stiffening relaxation");
    elastic.distance_exponent   = prm.get_double("Distance exponent");
    elastic.distance_scale      = prm.get_double("Distance scale");
    elastic.current_stiffening =
      elastic.incremental || prm.get("Stiffening Jacobian") == "current";
    elastic.tolerance = parse_auto_or_positive(prm.get("Solver tolerance"),
                                               0.0,
                                               "Mesh motion",
                                               "Solver tolerance");
    elastic.projection_vectors = prm.get_integer("Projection vectors");
    minimum_jacobian_ratio     = prm.get_double("Minimum Jacobian ratio");
    velocity_at_alpha_m        = prm.get("Mesh velocity level") == "alpha_m";
    boundaries = BoundaryDisplacementParameters::parse_boundary_subsections(
      prm, names, boundary_choices());
    prm.leave_subsection();
  }



  template <int dim>
  MeshMotionComponent<dim>::MeshMotionComponent(
    const SceneContext<dim> &context)
    : context(context)
    , dofs(context.triangulation)
  {}



  template <int dim>
  void
  MeshMotionComponent<dim>::declare_parameters(dealii::ParameterHandler &prm,
                                               const InputFile          &input)
  {
    MeshMotionParameters::declare_parameters(prm, input, dim);
  }



  template <int dim>
  std::string
  MeshMotionComponent<dim>::name() const
  {
    return "mesh motion";
  }



  template <int dim>
  Block
  MeshMotionComponent<dim>::block() const
  {
    // Driven by data it moves the mesh in its predictor, before the fluid's
    // step; following a conforming wall it solves after the fluid-wall
    // block of each pass (app/block_iteration.h).
    return Block::mesh_motion;
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::connect(
    const std::vector<Component<dim> *> &components)
  {
    unsigned int user_degree    = 0;
    double       user_tolerance = std::numeric_limits<double>::infinity();
    for (auto *c : components)
      {
        if (auto *k = dynamic_cast<const WallKinematics<dim> *>(c))
          wall_kinematics = k;
        if (auto *w = dynamic_cast<const ConformingWall<dim> *>(c))
          wall = w;
        if (auto *u = dynamic_cast<const MovingMeshUser *>(c))
          {
            user_degree    = std::max(user_degree, u->geometry_degree());
            user_tolerance = std::min(user_tolerance, u->geometry_tolerance());
          }
      }
    // Solver tolerance = auto: the tightest accuracy a user needs
    if (params.elastic.tolerance == 0)
      params.elastic.tolerance =
        std::isfinite(user_tolerance) ? user_tolerance : 1e-10;
    // Degree = 0: the degree of the components assembled on the mesh.
    if (params.degree == 0)
      params.degree = user_degree > 0 ? user_degree : 1;
    if (wall_kinematics == nullptr)
      wall = nullptr;
    check_input(wall == nullptr || !prescribed,
                "Mesh motion",
                "Method",
                "with a conforming wall the mesh follows the wall: use Method "
                "= elastic.");
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::add_wall_constraints(
    dealii::AffineConstraints<double> &c,
    const bool                         with_values) const
  {
    const auto &u = wall_kinematics->wall_displacement();
    for (const auto &m : wall_dofs)
      if (c.can_store_line(m.first) && !c.is_constrained(m.first))
        {
          c.add_line(m.first);
          if (with_values)
            c.set_inhomogeneity(m.first, u[m.second]);
        }
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::parse_parameters(dealii::ParameterHandler &prm)
  {
    params.parse_parameters(prm, context.boundary_names);
    const std::string section = "Mesh motion";
    if (params.method == MeshMotionParameters::Method::prescribed)
      prescribed = std::make_unique<Expression<dim>>(
        params.displacement, dim, context.constants, section, "Displacement");
    else
      boundary_data.resolve(params.boundaries,
                            section,
                            context.boundary_names,
                            context.constants);
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::setup()
  {
    dealii::TimerOutput::Scope scope(context.timer, "mesh motion: setup");
    const MPI_Comm             comm = context.mpi_communicator;
    fe =
      std::make_unique<dealii::FESystem<dim>>(dealii::FE_Q<dim>(params.degree),
                                              dim);
    dofs.distribute_dofs(*fe);
    owned    = dofs.locally_owned_dofs();
    relevant = dealii::DoFTools::extract_locally_relevant_dofs(dofs);


    reference = std::make_unique<dealii::MappingQCache<dim>>(params.degree);
    // the undeformed geometry, from the manifolds (curved walls), once
    reference->initialize(dealii::MappingQ<dim>(params.degree),
                          context.triangulation);
    // The moving mappings have degree >= 2 even for Q1: deal.II 9.4's
    // FEValues takes cells that are translations of each other in the
    // undeformed mesh to be similar under a degree-1 MappingQCache and
    // reuses their Jacobians, which is wrong once the mesh moves (a Q1
    // displacement is represented exactly by a Q2 mapping).
    const unsigned int moving_degree = std::max(2U, params.degree);
    current_mapping =
      std::make_unique<dealii::MappingQCache<dim>>(moving_degree);
    step_mapping = std::make_unique<dealii::MappingQCache<dim>>(moving_degree);
    if (params.elastic.current_stiffening)
      base_mapping =
        std::make_unique<dealii::MappingQCache<dim>>(moving_degree);

    hanging.clear();
    hanging.reinit(relevant);
    dealii::DoFTools::make_hanging_node_constraints(dofs, hanging);
    hanging.close();

    // (following a wall, the constraints need the fluid's DoFs: they are
    // made in initialize(), after every component's setup)
    if (wall == nullptr)
      make_homogeneous_constraints();
    for (auto *v : {&d_old, &d_new, &v_old, &v_new, &a_old, &a_new, &work})
      v->reinit(owned, comm);
    for (auto *v : {&d_current, &v_current, &d_step, &v_step, &d_base})
      v->reinit(owned, relevant, comm);

    if (!moves())
      {
        check_moving_boundary(params.elastic.distance_exponent == 0);
        if (context.verbosity >= 1 &&
            dealii::Utilities::MPI::this_mpi_process(comm) == 0)
          std::cout << "mesh motion: no boundary moves and there is no wall "
                       "to follow: the mesh stays fixed, nothing is solved"
                    << std::endl;
      }
    else if (!prescribed && wall == nullptr)
      setup_elastic();
    output = std::make_unique<FieldOutput<dim>>(context.output_directory,
                                                "mesh",
                                                context.output_format,
                                                comm);
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::setup_elastic()
  {
    elastic = std::make_unique<ElasticMeshSolver<dim>>(
      dofs, *reference, params.elastic, context.mpi_communicator);
    if (params.elastic.distance_exponent > 0)
      setup_boundary_distance();
    elastic->setup(owned, relevant, hanging, homogeneous);
    if (params.elastic.distance_exponent > 0 && context.verbosity >= 1 &&
        dealii::Utilities::MPI::this_mpi_process(context.mpi_communicator) == 0)
      std::cout << "mesh motion: distance stiffening to "
                << moving_boundary.n_faces()
                << " moving faces, d_s = " << elastic->distance_scale()
                << std::endl;
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::setup_boundary_distance()
  {
    // the faces of the moving boundary, each once: between an owned wall
    // cell and a fluid cell, and the owned cells' faces on a boundary of
    // Type = displacement (undeformed vertices)
    std::vector<dealii::Point<dim>> vertices;
    const auto                      add = [&](const auto &face) {
      vertices.clear();
      for (const auto v : face->vertex_indices())
        vertices.push_back(face->vertex(v));
      moving_boundary.add_face(vertices);
    };
    for (const auto &cell : context.triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto f : cell->face_indices())
          {
            if (cell->at_boundary(f))
              {
                if (boundary_data.moving.count(cell->face(f)->boundary_id()) >
                    0)
                  add(cell->face(f));
              }
            else if (wall != nullptr &&
                     wall->is_wall_cell(cell->material_id()) &&
                     !wall->is_wall_cell(cell->neighbor(f)->material_id()))
              add(cell->face(f));
          }
    moving_boundary.gather(context.mpi_communicator);
    check_moving_boundary(moving_boundary.n_faces() > 0);
    elastic->set_boundary_distance(moving_boundary);
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::make_homogeneous_constraints()
  {
    if (wall != nullptr)
      {
        // Mesh and fluid DoFs of the wall's cells (owned and ghost), matched
        // through the cell-local numbering of the same FE_Q(k)^dim. A
        // coarser fluid neighbour: the DoFs of its face constrain the wall
        // cell's hanging ones, so they follow the wall as well.
        const auto &fluid_dofs = wall_kinematics->wall_dof_handler();
        check_input(fluid_dofs.get_fe().degree == params.degree,
                    "Mesh motion",
                    "Degree",
                    "the mesh follows the wall: its degree must be the "
                    "fluid's (Degree = 0).");
        std::vector<unsigned int> components(dim);
        for (unsigned int d = 0; d < dim; ++d)
          components[d] = d;
        wall_dofs = DoFMap<dim>(
                      dofs,
                      fluid_dofs,
                      components,
                      relevant,
                      [this](const auto &cell) {
                        return !cell->is_artificial() &&
                               wall->is_wall_cell(cell->material_id());
                      },
                      true)
                      .pairs();
      }

    constraints_cached = false;
    homogeneous.clear();
    homogeneous.reinit(relevant);
    homogeneous.merge(hanging);
    if (wall != nullptr)
      add_wall_constraints(homogeneous, false);
    if (!prescribed)
      {
        for (const auto &b : boundary_data.displacement)
          dealii::VectorTools::interpolate_boundary_values(
            *reference,
            dofs,
            b.first,
            dealii::Functions::ZeroFunction<dim>(dim),
            homogeneous);
        if (!boundary_data.slide.empty())
          dealii::VectorTools::compute_no_normal_flux_constraints(
            dofs, 0, boundary_data.slide, homogeneous, *reference);
      }
    homogeneous.close();
  }



  template <int dim>
  bool
  MeshMotionComponent<dim>::moves() const
  {
    return prescribed || wall != nullptr || !boundary_data.moving.empty();
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::make_constraints(const double t)
  {
    const auto boundary_values = [&](const dealii::types::boundary_id b) {
      auto &function = boundary_data.displacement.at(b)->function();
      function.set_time(t);
      std::map<dealii::types::global_dof_index, double> values;
      dealii::VectorTools::interpolate_boundary_values(
        *reference, dofs, b, function, values);
      return values;
    };
    if (constraints_cached)
      {
        if (!wall_data_lines.empty())
          {
            const auto &u = wall_kinematics->wall_displacement();
            for (const auto &line : wall_data_lines)
              constraints.set_inhomogeneity(line.first, u[line.second]);
          }
        for (const auto &b : boundary_data.displacement)
          {
            if (boundary_data.moving.count(b.first) == 0)
              continue; // fixed: zero at all times
            const auto values = boundary_values(b.first);
            for (const auto &line : boundary_data_lines)
              if (line.second == b.first)
                constraints.set_inhomogeneity(line.first,
                                              values.at(line.first));
          }
        return;
      }
    constraints.clear();
    constraints.reinit(relevant);
    constraints.merge(hanging);
    wall_data_lines.clear();
    boundary_data_lines.clear();
    std::set<dealii::types::global_dof_index> data;
    if (wall != nullptr)
      {
        add_wall_constraints(constraints, true);
        for (const auto &m : wall_dofs)
          if (constraints.can_store_line(m.first) &&
              !hanging.is_constrained(m.first) && data.insert(m.first).second)
            wall_data_lines.emplace_back(m.first, m.second);
      }
    // as VectorTools::interpolate_boundary_values does, with a record of
    // the lines
    for (const auto &b : boundary_data.displacement)
      for (const auto &value : boundary_values(b.first))
        if (constraints.can_store_line(value.first) &&
            !constraints.is_constrained(value.first))
          {
            constraints.add_line(value.first);
            constraints.set_inhomogeneity(value.first, value.second);
            boundary_data_lines.emplace_back(value.first, b.first);
          }
    if (!boundary_data.slide.empty())
      dealii::VectorTools::compute_no_normal_flux_constraints(
        dofs, 0, boundary_data.slide, constraints, *reference);
    // Cacheable when no line refers to a line with data: close() would
    // fold the data into that line's inhomogeneity.
    for (const auto &line : boundary_data_lines)
      data.insert(line.first);
    bool refers = false;
    for (const auto &line : constraints.get_lines())
      for (const auto &entry : line.entries)
        refers = refers || data.count(entry.first) > 0;
    constraints.close();
    constraints_cached = !refers;
  }



  template <int dim>
  unsigned int
  MeshMotionComponent<dim>::compute_displacement(
    const double                           t,
    dealii::TrilinosWrappers::MPI::Vector &d)
  {
    if (prescribed)
      {
        prescribed->function().set_time(t);
        dealii::VectorTools::interpolate(*reference,
                                         dofs,
                                         prescribed->function(),
                                         d);
        hanging.distribute(d);
        return 0;
      }
    if (!moves())
      {
        d = 0;
        return 0;
      }
    make_constraints(t);
    if (params.elastic.current_stiffening && !base_assembled)
      {
        d_base = d_old;
        initialize_mapping(*base_mapping, d_base);
        elastic->assemble(params.elastic.incremental ? *base_mapping :
                                                       *reference,
                          *base_mapping);
        base_assembled = true;
      }
    const unsigned int its =
      elastic->solve(constraints,
                     homogeneous,
                     d,
                     params.elastic.incremental ? &d_old : nullptr);
    total_iterations += its;
    return its;
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::update_geometry(const TimeStepInfo *step)
  {
    d_current = d_new;
    v_current = v_new;
    if (step == nullptr)
      {
        d_step = d_new;
        v_step = v_new;
      }
    else
      {
        const double af = step->scheme.alpha_f;
        const double av = params.velocity_at_alpha_m ? step->scheme.alpha_m :
                                                       step->scheme.alpha_f;
        work.equ(1.0 - af, d_old);
        work.add(af, d_new);
        d_step = work;
        work.equ(1.0 - av, v_old);
        work.add(av, v_new);
        v_step = work;
      }
    initialize_mapping(*current_mapping, d_current);
    initialize_mapping(*step_mapping, d_step);
    ++geometry_version;
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::initialize_mapping(
    dealii::MappingQCache<dim>                  &cache,
    const dealii::TrilinosWrappers::MPI::Vector &d) const
  {
    // The support points of MappingQ(m) are those of FE_Q(m) in its
    // hierarchic order (Gauss-Lobatto points): the undeformed position plus
    // the displacement there.
    const dealii::FE_Q<dim>       points_fe(cache.get_degree());
    const dealii::Quadrature<dim> points(points_fe.get_unit_support_points());
    dealii::Threads::ThreadLocalStorage<std::unique_ptr<dealii::FEValues<dim>>>
      storage;
    cache.initialize(
      context.triangulation,
      [&](const typename dealii::Triangulation<dim>::cell_iterator &cell) {
        auto &fv = storage.get();
        if (!fv)
          fv = std::make_unique<dealii::FEValues<dim>>(
            *reference, // cached undeformed geometry (no manifold queries)
            *fe,
            points,
            dealii::update_values | dealii::update_quadrature_points);
        fv->reinit(cell);
        std::vector<dealii::Point<dim>> result(points.size());
        for (unsigned int q = 0; q < points.size(); ++q)
          result[q] = fv->quadrature_point(q);
        // (the cache also holds parent and artificial cells; only active
        // cells with DoF values are moved, the others are never used)
        if (!cell->is_active() || cell->is_artificial())
          return result;
        const typename dealii::DoFHandler<dim>::active_cell_iterator dof_cell(
          &context.triangulation, cell->level(), cell->index(), &dofs);
        dealii::Vector<double> local(fe->n_dofs_per_cell());
        dof_cell->get_dof_values(d, local);
        for (unsigned int i = 0; i < local.size(); ++i)
          {
            const unsigned int c = fe->system_to_component_index(i).first;
            for (unsigned int q = 0; q < points.size(); ++q)
              result[q][c] += local[i] * fv->shape_value_component(i, q, c);
          }
        return result;
      });
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::initialize(const double t0)
  {
    if (wall != nullptr && !elastic)
      {
        dealii::TimerOutput::Scope scope(context.timer, "mesh motion: setup");
        make_homogeneous_constraints();
        setup_elastic();
      }
    dealii::TimerOutput::Scope scope(context.timer, "mesh motion: solve");
    compute_displacement(t0, d_new);
    // v_0 = dd/dt(t0) by a central difference of the data (the problem is
    // linear in the data); the step is small against any time scale the
    // time step resolves.
    const double eps =
      1e-3 * (context.time.time_step > 0 ? context.time.time_step : 1.0);
    compute_displacement(t0 + eps, v_new);
    compute_displacement(t0 - eps, work);
    v_new -= work;
    v_new *= 0.5 / eps;
    if (context.time.mode == TimeParameters::Mode::steady)
      v_new = 0;
    d_old = d_new;
    v_old = v_new;
    a_old = 0; // (the fluid's initial rate on a conforming wall is zero too)
    a_new = 0;
    // (the initial data were solved on the undeformed mesh, where d_old = 0)
    base_assembled = d_old.linfty_norm() == 0.0;
    update_geometry(nullptr);
    current_min_ratio = minimum_jacobian_ratio().first;
    check_input(current_min_ratio > params.minimum_jacobian_ratio,
                "Mesh motion",
                "Displacement",
                "the initial mesh displacement leaves a cell with Jacobian "
                "ratio " +
                  std::to_string(current_min_ratio) +
                  ", below Minimum Jacobian ratio.");
  }



  template <int dim>
  SolveReport
  MeshMotionComponent<dim>::solve_steady()
  {
    return SolveReport();
  }



  template <int dim>
  SolveReport
  MeshMotionComponent<dim>::predict(const TimeStepInfo &step)
  {
    SolveReport                report;
    dealii::TimerOutput::Scope scope(context.timer, "mesh motion: solve");
    dealii::Timer              timer;
    if (wall != nullptr)
      {
        // Following the wall: extrapolate d_n + dt v_n until the fluid-wall
        // solve of the first coupling pass gives the wall's displacement.
        d_new = d_old;
        d_new.add(step.dt, v_old);
        last_iterations = 0;
      }
    else
      {
        report.linear_iterations = compute_displacement(step.t_new, d_new);
        last_iterations          = report.linear_iterations;
      }
    solve_time += timer.wall_time();
    return finish_step(step, report);
  }



  template <int dim>
  SolveReport
  MeshMotionComponent<dim>::finish_step(const TimeStepInfo &step,
                                        SolveReport         report)
  {
    // a fixed mesh: d = v = 0 and the geometry of initialize()
    if (!moves())
      return report;
    dealii::Timer timer;
    const double  gamma = step.scheme.gamma;
    const double  dt    = step.dt;
    if (wall != nullptr)
      {
        // Following a conforming wall: the Newmark relations by which the
        // fluid-wall system integrates the wall's displacement from its
        // velocity u and rate a,
        //   d_{n+1} = d_n + dt v_n + dt^2 ((1/2 - beta) a_n + beta a_{n+1}),
        //   v_{n+1} = v_n + dt ((1 - gamma) a_n + gamma a_{n+1}),
        // so that on the wall's nodes the mesh velocity is the wall's
        // velocity, which is the fluid's on the interface: no fluid crosses
        // the moving interface (the first-order relation below would give
        // v_{n+1} = u_{n+1} - dt a_n / 2 there at rho_inf = 0).
        const double beta = step.scheme.beta;
        a_new             = d_new;
        a_new -= d_old;
        a_new.add(-dt, v_old, -dt * dt * (0.5 - beta), a_old);
        a_new *= 1.0 / (beta * dt * dt);
        v_new = v_old;
        v_new.add(dt * (1.0 - gamma), a_old, dt * gamma, a_new);
      }
    else
      {
        // v_{n+1} = (d_{n+1} - d_n) / (gamma dt) - (1 - gamma) / gamma v_n
        v_new = d_new;
        v_new -= d_old;
        v_new *= 1.0 / (gamma * dt);
        v_new.add(-(1.0 - gamma) / gamma, v_old);
      }
    update_geometry(&step);
    const auto worst  = minimum_jacobian_ratio();
    current_min_ratio = worst.first;
    solve_time += timer.wall_time();
    if (!(worst.first > params.minimum_jacobian_ratio))
      {
        std::ostringstream m;
        m << "the mesh motion would leave the cell near (" << worst.second
          << ") with a Jacobian ratio J/J_ref = " << worst.first
          << " at t = " << step.t_new << ", below Mesh motion/Minimum "
          << "Jacobian ratio = " << params.minimum_jacobian_ratio
          << " (the cell is about to invert; reduce the displacement or "
             "refine the mesh there)";
        report.converged = false;
        report.diverged  = true;
        report.accepted  = false;
        report.message   = m.str();
      }
    return report;
  }



  template <int dim>
  SolveReport
  MeshMotionComponent<dim>::solve_step(const TimeStepInfo &step)
  {
    // Moved by data: predict() did the work.
    if (wall == nullptr)
      return SolveReport();
    // Following the wall: the elastic problem with the wall's displacement
    // on its cells (after the fluid-wall solve of this coupling pass).
    SolveReport                report;
    dealii::TimerOutput::Scope scope(context.timer, "mesh motion: solve");
    dealii::Timer              timer;
    report.linear_iterations = compute_displacement(step.t_new, d_new);
    last_iterations          = report.linear_iterations;
    solve_time += timer.wall_time();
    return finish_step(step, report);
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::accept_step(const TimeStepInfo &)
  {
    d_old          = d_new;
    v_old          = v_new;
    a_old          = a_new;
    base_assembled = false;
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::reject_step()
  {
    d_new = d_old;
    v_new = v_old;
    a_new = a_old;
    update_geometry(nullptr);
    current_min_ratio = minimum_jacobian_ratio().first;
  }



  template <int dim>
  std::pair<double, dealii::Point<dim>>
  MeshMotionComponent<dim>::minimum_jacobian_ratio() const
  {
    // Gauss points and the vertices (where a cell inverts first).
    const dealii::QGauss<dim>        gauss(params.degree + 1);
    const dealii::QGaussLobatto<dim> lobatto(2);
    std::vector<dealii::Point<dim>>  points(gauss.get_points());
    points.insert(points.end(),
                  lobatto.get_points().begin(),
                  lobatto.get_points().end());
    const dealii::Quadrature<dim> quadrature(points);
    dealii::FEValues<dim>         ref(*reference,
                              *fe,
                              quadrature,
                              dealii::update_jacobians);
    dealii::FEValues<dim>         cur(*current_mapping,
                              *fe,
                              quadrature,
                              dealii::update_jacobians |
                                dealii::update_quadrature_points);
    double                        worst = std::numeric_limits<double>::max();
    dealii::Point<dim>            where;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          ref.reinit(cell);
          cur.reinit(cell);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const double r =
                cur.jacobian(q).determinant() / ref.jacobian(q).determinant();
              if (r < worst)
                {
                  worst = r;
                  where = cur.quadrature_point(q);
                }
            }
        }
    // the location of the global minimum
    const auto all =
      dealii::Utilities::MPI::all_gather(context.mpi_communicator,
                                         std::make_pair(worst, where));
    auto best = all[0];
    for (const auto &a : all)
      if (a.first < best.first)
        best = a;
    return best;
  }



  template <int dim>
  FunctionalValues
  MeshMotionComponent<dim>::functionals(const TimeStepInfo &)
  {
    // Volume and its rate int div v dx = int v.n ds of the configuration
    // at t_{n+1}, over the fluid's cells: following a conforming wall, its
    // cells are left out (the solid's volume changes too, so only the
    // fluid's balances the flow through the fluid's boundaries).
    const dealii::QGauss<dim>                quadrature(params.degree + 1);
    dealii::FEValues<dim>                    fv(*current_mapping,
                             *fe,
                             quadrature,
                             dealii::update_gradients |
                               dealii::update_JxW_values);
    const dealii::FEValuesExtractors::Vector displacement(0);
    std::vector<double>                      div(quadrature.size());
    double                                   volume = 0, rate = 0;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned() &&
          (wall == nullptr || !wall->is_wall_cell(cell->material_id())))
        {
          fv.reinit(cell);
          fv[displacement].get_function_divergences(v_current, div);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              volume += fv.JxW(q);
              rate += div[q] * fv.JxW(q);
            }
        }
    volume = dealii::Utilities::MPI::sum(volume, context.mpi_communicator);
    rate   = dealii::Utilities::MPI::sum(rate, context.mpi_communicator);
    return {{"min_J", current_min_ratio}, {"volume", volume}, {"dV_dt", rate}};
  }



  template <int dim>
  void
  MeshMotionComponent<dim>::write_output(const unsigned int output_index,
                                         const double       time,
                                         const std::string &suffix)
  {
    dealii::TimerOutput::Scope scope(context.timer, "mesh motion: output");
    output->write(*current_mapping,
                  dofs,
                  d_current,
                  std::vector<std::string>(dim, "mesh_displacement"),
                  output_index,
                  time,
                  suffix);
  }



  template <int dim>
  std::string
  MeshMotionComponent<dim>::step_summary() const
  {
    std::ostringstream s;
    s << "min J/J_ref " << std::fixed << std::setprecision(3)
      << current_min_ratio;
    if (elastic)
      s << "  mesh CG " << last_iterations;
    return s.str();
  }



  template <int dim>
  std::map<std::string, unsigned long long>
  MeshMotionComponent<dim>::n_dofs() const
  {
    // (a mesh that never moves solves for nothing)
    return {{"mesh motion", moves() ? dofs.n_dofs() : 0}};
  }



  template <int dim>
  std::string
  MeshMotionComponent<dim>::description() const
  {
    if (!moves())
      return "static: no boundary moves and there is no wall to follow, "
             "nothing is solved (the fluid takes its fixed-mesh path)";
    const std::string field = "displacement Q" + std::to_string(params.degree) +
                              ", " + std::to_string(dofs.n_dofs()) + " DoFs";
    if (prescribed)
      return "prescribed " + field + ", interpolated every step";
    return "elastic " + field +
           (wall != nullptr ?
              ", one CG solve per coupling pass, following the wall" :
              ", one CG solve per step, driven by its moving boundaries");
  }



  template <int dim>
  std::map<std::string, unsigned long long>
  MeshMotionComponent<dim>::counters() const
  {
    if (!elastic)
      return {};
    return {{"mesh motion CG iterations", total_iterations}};
  }



  template <int dim>
  std::map<std::string, double>
  MeshMotionComponent<dim>::phase_times() const
  {
    return {{"mesh motion", solve_time},
            {"mesh motion setup", elastic ? elastic->setup_time : 0.0}};
  }



  template <int dim>
  const dealii::DoFHandler<dim> &
  MeshMotionComponent<dim>::displacement_dof_handler() const
  {
    return dofs;
  }

  template <int dim>
  const dealii::Mapping<dim> &
  MeshMotionComponent<dim>::mapping(
    const typename MeshKinematics<dim>::Level level) const
  {
    return level == MeshKinematics<dim>::Level::current ? *current_mapping :
                                                          *step_mapping;
  }

  template <int dim>
  const dealii::Mapping<dim> &
  MeshMotionComponent<dim>::reference_mapping() const
  {
    return *reference;
  }

  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector &
  MeshMotionComponent<dim>::displacement(
    const typename MeshKinematics<dim>::Level level) const
  {
    return level == MeshKinematics<dim>::Level::current ? d_current : d_step;
  }

  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector &
  MeshMotionComponent<dim>::velocity(
    const typename MeshKinematics<dim>::Level level) const
  {
    return level == MeshKinematics<dim>::Level::current ? v_current : v_step;
  }

  template <int dim>
  unsigned long
  MeshMotionComponent<dim>::version() const
  {
    return geometry_version;
  }



  template class MeshMotionComponent<2>;
  template class MeshMotionComponent<3>;

  VALVEFSI_REGISTER_COMPONENT(
    MeshMotionComponent,
    "mesh motion",
    "moves the mesh: a prescribed displacement field or a fictitious "
    "linear-elastic problem with Jacobian-based stiffening driven by "
    "boundary displacements (subsection Mesh motion).")
} // namespace valvefsi
