#ifndef valvefsi_coupling_immersed_coupling_h
#define valvefsi_coupling_immersed_coupling_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/fe/fe_q.h>

#include <valvefsi/core/component.h>
#include <valvefsi/coupling/fluid_cell_terms.h>
#include <valvefsi/coupling/immersed_fluid.h>
#include <valvefsi/coupling/immersed_point_location.h>
#include <valvefsi/coupling/immersed_surface.h>

#include <memory>
#include <vector>

namespace valvefsi
{
  /// The parameters of subsection "Immersed coupling".
  struct ImmersedCouplingParameters
  {
    double tangential_penalty = 2e2; ///< tau_TAN
    double normal_penalty     = 2e3; ///< tau_NOR
    bool   multiplier         = true;
    double relaxation         = 0;    ///< r: lambda <- (lambda + ...)/(1 + r)
    double tau_m_scaling      = 1e6;  ///< s_shell
    double band_width         = 0.75; ///< in cell diameters
    double location_tolerance = 1e-6;
    bool   incremental        = true;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * The component "immersed coupling": the dynamic augmented Lagrangian
   * (DAL) coupling of an immersed Kirchhoff-Love shell with the ALE-VMS
   * fluid (Hsu et al. 2015, Secs. 2.4-2.5; Kamensky et al. 2015). With u_1
   * the fluid velocity and u_2 the shell velocity at the shell's Gauss
   * points (time level t_{n+alpha_f}), n the shell normal and
   * beta = tau_TAN (I - n x n) + tau_NOR n x n, the fluid's residual gets
   *   + int_Gamma w_1 . (lambda n + beta (u_1 - u_2)) dA
   * and the shell's the opposite (the shell receives the force
   * lambda n + beta (u_1 - u_2)), both with their velocity tangents. The
   * multiplier lambda (one scalar per Gauss point) is held fixed in the
   * step and updated after it: lambda <- (lambda + tau_NOR (u_1 - u_2).n)
   * / (1 + r) with the slip at t_{n+alpha_f}. Near the shell (cells within
   * Band width cell diameters of a shell point) tau_M is divided by
   * sqrt(s_shell) (s_shell multiplies the denominator of tau_M).
   *
   * It solves nothing itself (Block::coupling): in each pass of the block
   * iteration it hands the fluid the shell's points before the flow solve
   * and the shell the fluid's velocity before the structure solve; it takes
   * up the new geometry and reports the kinematic constraint violation
   * after each pass, and updates the multiplier after the passes. It finds
   * the fluid (ImmersedFluid) and the shell (ImmersedSurface) in
   * connect(); the fluid finds it as FluidCellTerms.
   */
  template <int dim>
  class ImmersedCoupling : public Component<dim>, public FluidCellTerms<dim>
  {
  public:
    explicit ImmersedCoupling(const SceneContext<dim> &context);

    static void
    declare_parameters(dealii::ParameterHandler &prm, const InputFile &);

    std::string
    name() const override
    {
      return "immersed coupling";
    }

    Block
    block() const override
    {
      return Block::coupling;
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override;
    void
    connect(const std::vector<Component<dim> *> &components) override;
    void
    setup() override;
    void
    initialize(const double t0) override;
    SolveReport
    solve_steady() override;
    SolveReport
    predict(const TimeStepInfo &step) override;
    SolveReport
    solve_step(const TimeStepInfo &step) override;
    void
    exchange(const Block next, const TimeStepInfo &step) override;
    void
    follow_geometry(const TimeStepInfo &step) override;
    void
    finish_passes(const TimeStepInfo &step) override;
    void
    accept_step(const TimeStepInfo &step) override;
    FunctionalValues
    functionals(const TimeStepInfo &step) override;
    void
    write_output(const unsigned int output_index,
                 const double       time,
                 const std::string &suffix) override;
    std::string
    step_summary() const override;
    std::map<std::string, unsigned long long>
    n_dofs() const override;

    std::string
    description() const override;
    std::map<std::string, double>
    phase_times() const override;

    // FluidCellTerms
    bool
    acts_on(const typename dealii::Triangulation<dim>::active_cell_iterator
              &cell) const override;
    double
    tau_m_scaling(
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
      const override;
    void
    add_cell(const typename FluidCellTerms<dim>::Cell &cell,
             const bool                                with_matrix,
             std::vector<double>                      &R,
             std::vector<double>                      &K) const override;

    /// The multiplier at every point (replicated).
    const std::vector<double> &
    multiplier() const
    {
      return lambda;
    }

  private:
    /// The shell's points at its iterate; located (again) if the shell or
    /// the mesh moved (on @p mapping, default the fluid's); penalty tensors
    /// and the tau_M band.
    void
    update_surface(const dealii::Mapping<dim> *mapping = nullptr);

    /// The fluid velocity u_1 at the points at t_n + w (t_{n+1} - t_n):
    /// evaluated by the owners of the points' cells, summed over the ranks.
    void
    fluid_velocity(const double                       w,
                   std::vector<dealii::Tensor<1, 3>> &result) const;

    /// The shell's load from u_1 at t_{n+alpha_f}.
    void
    update_load(const TimeStepInfo &step);

    /// The kinematic constraint violation (u_1 - u_2).n at t_{n+1}.
    void
    measure_violation();

    void
    update_band(const dealii::Mapping<dim> &mapping);

    /// Locate the shell's initial points; an InputError if none is inside
    /// the fluid mesh.
    void
    check_placement();

    const SceneContext<dim>                    &context;
    ImmersedCouplingParameters                  params;
    ImmersedFluid<dim>                         *fluid   = nullptr;
    ImmersedSurface                            *surface = nullptr;
    std::unique_ptr<dealii::FE_Q<dim>>          scalar_fe;
    std::unique_ptr<ImmersedPointLocation<dim>> location;

    ImmersedSurface::Points                    points;
    std::vector<dealii::SymmetricTensor<2, 3>> beta;
    std::vector<double>                        lambda, lambda_next;
    std::vector<dealii::Tensor<1, 3>>          u1, u1_new;
    /// shape values of scalar_fe at the local points (n_s per point)
    std::vector<double> shape;
    /// factor on tau_M per active cell (1 away from the shell)
    std::vector<float> band;
    unsigned long      surface_version = ~0UL, mesh_version = ~0UL;

    /// measures of the last pass / step
    double violation_rms = 0, violation_max = 0;
    double slip_flux = 0; ///< int (u_1 - u_2).n dA: flow through the shell
    double multiplier_change = 0;
    dealii::Tensor<1, 3> fluid_force, shell_force;
    unsigned int         band_cells = 0;

    double         location_time = 0, load_time = 0, multiplier_time = 0;
    mutable double fluid_terms_time = 0;
  };
} // namespace valvefsi

#endif
