# Tests of the cardiovascular-flow issue: ALE on moving meshes, mesh motion,
# outflow models, backflow stabilization, LV pressure inflow.

# --- Geometric conservation (uniform flow on a moving mesh) ----------------
# Exact: u = (1, 0.5), p = 0 for every mesh motion; required to round-off.
valvefsi_test(NAME ale/gcl-2d LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/gcl-2d.prm --output-dir ${OUT}/gcl-2d
  --check "L2_u_error:0:1e-12:abs:max" --check "L2_p_error:0:1e-12:abs:max"
  --check "min_J:0.55:0.45:abs:min")
valvefsi_test(NAME ale/gcl-2d-q1 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/gcl-2d.prm --output-dir ${OUT}/gcl-2d-q1 --set Fluid/Degree=1
  --check "L2_u_error:0:1e-12:abs:max" --check "L2_p_error:0:1e-12:abs:max")
# The same with the matrix-free residual and Jacobian (MatrixFreeVms), whose
# geometry follows the mesh: the discrete GCL holds to round-off as well.
valvefsi_test(NAME ale/gcl-2d-matrix-free LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/gcl-2d.prm --output-dir ${OUT}/gcl-2d-matrix-free
  --set "Fluid/Jacobian operator=matrix-free"
  --check "L2_u_error:0:1e-12:abs:max" --check "L2_p_error:0:1e-12:abs:max")
# Uniform flow with gravity (tests/prm/gcl-hydrostatic-2d.prm), np = 2.
valvefsi_test(NAME ale/gcl-2d-hydrostatic LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --np 2
  --prm ${TPRM}/gcl-hydrostatic-2d.prm --output-dir ${OUT}/gcl-2d-hydrostatic
  --check "L2_u_error:0:1e-11:abs:max" --check "L2_p_error:0:1e-11:abs:max")

# --- Manufactured solutions on moving meshes -------------------------------
# Kovasznay flow on a curved mesh that moves (spatial orders as for the
# fixed mesh: L2(u) >= k + 1 - 0.2, H1(u) >= k - 0.2, L2(p) >= k - 0.2).
valvefsi_test(NAME ale/kovasznay-moving-q1 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/kovasznay-moving-2d.prm --set Fluid/Degree=1
  --output-dir ${OUT}/kovasznay-moving-q1
  --vary "Geometry/Global refinement" --values 4 5 6
  --order L2_u_error:1.8 --order H1_u_error:0.8 --order L2_p_error:0.8)
valvefsi_test(NAME ale/kovasznay-moving-q2 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/kovasznay-moving-2d.prm --set Fluid/Degree=2
  --output-dir ${OUT}/kovasznay-moving-q2
  --vary "Geometry/Global refinement" --values 3 4 5
  --order L2_u_error:2.8 --order H1_u_error:1.8 --order L2_p_error:1.8)
# Q2 with the matrix-free residual and Jacobian on the moving mesh: the
# same orders.
valvefsi_test(NAME ale/kovasznay-moving-q2-matrix-free LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/kovasznay-moving-2d.prm --set Fluid/Degree=2
  --set "Fluid/Jacobian operator=matrix-free"
  --output-dir ${OUT}/kovasznay-moving-q2-matrix-free
  --vary "Geometry/Global refinement" --values 3 4 5
  --order L2_u_error:2.8 --order H1_u_error:1.8 --order L2_p_error:1.8)
# Rotation flow on an affinely moving mesh: no spatial error, temporal
# order of generalized-alpha with the moving geometry >= 1.8.
valvefsi_test(NAME ale/rotation-moving-2d LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/rotation-moving-2d.prm --output-dir ${OUT}/rotation-moving-2d
  --vary "Time/Time step" --values 0.1 0.05 0.025 0.0125
  --order L2_u_error:1.8 --order L2_p_error:1.8)

# --- Womersley flow (Womersley 1955; ../shared/REFERENCES.md) --------------
# Flow rate and centreline velocity within 3 % of the analytic solution.
valvefsi_test(NAME womersley/pipe-3d LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/womersley.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley --tolerance 0.03)
valvefsi_test(NAME mpi/womersley-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/womersley.prm
  --output-dir ${OUT}/womersley-np2 --b-np 2 --all 1e-6 --floor 1e-3)
# run.json's private peak memory (VmHWM less the shared libraries' pages)
# against the largest RssAnon sampled from outside the process, to 10 % +
# 5 MB, and at least 50 MB below the whole peak.
valvefsi_test(NAME womersley/private-memory LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/private_memory.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley-private-memory
  --set "Geometry/Global refinement=1" --set "Time/End time=0.1")
# Convergence under refinement in space and time (h and dt halved).
valvefsi_test(NAME womersley/convergence LABEL long NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/womersley.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --np 2
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley-convergence
  --refinements 0 1 2 --time-steps 0.05 0.025 0.0125 --tolerance 0.03)

# --- Lumped outflow models -------------------------------------------------
# Outlet pressure against the resistance law and the RCR ODE driven by the
# imposed Q(t) (RCR values of ../shared/REFERENCES.md: R_p = 121,
# C = 1.5e-5, R_d = 1212; resistance of the paper: p0 = 80 mmHg, R = 70),
# within 1 %; Newton iterations per step bounded (implicit outflow).
valvefsi_test(NAME outflow/resistance LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/lumped_outflow.py --exe ${EXE}
  --prm ${TPRM}/pipe-outflow.prm --output-dir ${OUT}/outflow-resistance
  --model resistance --tolerance 0.01 --max-newton 6)
valvefsi_test(NAME outflow/rcr LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/lumped_outflow.py --exe ${EXE}
  --prm ${TPRM}/pipe-outflow.prm --output-dir ${OUT}/outflow-rcr
  --model rcr --pc0 5000 --pd 1000 --tolerance 0.01 --max-newton 6)
# The tangent of the implicit resistance is exact: with a strong coupling
# (R = 1e5) and a new Jacobian every iteration Newton converges
# quadratically (<= 3.5 iterations per step on average).
valvefsi_test(NAME outflow/resistance-newton LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/lumped_outflow.py --exe ${EXE}
  --prm ${TPRM}/pipe-outflow.prm --output-dir ${OUT}/outflow-newton
  --model resistance --R 1e5 --tolerance 0.01 --max-newton 3.5
  --set "Time/End time=0.04"
  --set "Fluid/Nonlinear solver/Jacobian update=every iteration"
  --set "Fluid/Linear solver/Adaptive tolerance=false"
  --set "Fluid/Linear solver/Relative tolerance=1e-10")
valvefsi_test(NAME mpi/rcr-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${TPRM}/pipe-outflow.prm
  --set "Time/End time=0.1" --set "Fluid/Initial conditions/Pressure=1210"
  --output-dir ${OUT}/rcr-np2 --b-np 2 --all 1e-6 --floor 1e-3)

# --- Backflow stabilization: flow reversal at the outlet -------------------
valvefsi_test(NAME stability/backflow-unstabilized LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/backflow-2d.prm --output-dir ${OUT}/backflow-off
  --set "Fluid/Boundary conditions/outflow/Backflow stabilization=0"
  --set Output/Format=vtu --set Output/Interval=0
  --expect-status diverged --expect-message "Newton"
  --expect-file fluid_last_good.pvd)
valvefsi_test(NAME stability/backflow-stabilized LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/backflow-2d.prm --output-dir ${OUT}/backflow-on
  --check "Q(outflow):-0.5:0.5:abs:min" --check "time:2:1e-12")

# --- Mesh motion -----------------------------------------------------------
# Pipe with a radially pulsing wall: all Jacobians positive and the mass
# balance Q_in - Q_out = dV/dt to 1e-6 relative. With rho_inf = 0
# (alpha_f = 1) the continuity equation is enforced on the configuration at
# t_{n+1}, so the balance holds to the solver tolerance at every step.
valvefsi_test(NAME mesh/pipe-wall-motion LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/mass_balance.py --exe ${EXE}
  --prm ${TPRM}/pipe-wall-motion.prm --output-dir ${OUT}/pipe-wall-motion
  --flow "Q(inflow)" --flow "Q(outflow)" --tolerance 1e-6 --fd-tolerance 0.1)
# With rho_inf = 0.5 the balance is enforced at t_{n+alpha_f}; at t_{n+1}
# it holds to the O(dt^2) time-integration error.
valvefsi_test(NAME mesh/pipe-wall-motion-alpha LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/mass_balance.py --exe ${EXE}
  --prm ${TPRM}/pipe-wall-motion.prm --output-dir ${OUT}/pipe-wall-motion-a
  --set "Time/Spectral radius=0.5"
  --flow "Q(inflow)" --flow "Q(outflow)" --tolerance 1e-3 --fd-tolerance 0.05)
valvefsi_test(NAME mpi/pipe-wall-motion-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${TPRM}/pipe-wall-motion.prm
  --set "Time/End time=0.25"
  --output-dir ${OUT}/pipe-wall-motion-np2 --b-np 2 --all 1e-6 --floor 1e-3)
# The matrix-free residual and Jacobian on the pulsing pipe (the elastic
# mesh motion moves every cell in every step): the same mass balance, and on
# 2 ranks with the Q1 iso Q2 preconditioner the functionals of the assembled
# Jacobian on 1 rank to the solver tolerance.
valvefsi_test(NAME mesh/pipe-wall-motion-matrix-free LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/mass_balance.py --exe ${EXE}
  --prm ${TPRM}/pipe-wall-motion.prm --output-dir ${OUT}/pipe-wall-motion-mf
  --set "Fluid/Jacobian operator=matrix-free"
  --flow "Q(inflow)" --flow "Q(outflow)" --tolerance 1e-6 --fd-tolerance 0.1)
valvefsi_test(NAME mpi/pipe-wall-motion-matrix-free-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${TPRM}/pipe-wall-motion.prm
  --set "Time/End time=0.25"
  --b-set "Fluid/Jacobian operator=matrix-free"
  --b-set "Fluid/Preconditioner matrix=Q1 iso Q2"
  --output-dir ${OUT}/pipe-wall-motion-mf-np2 --b-np 2 --all 1e-6 --floor 1e-3)
# A motion that would invert cells stops the run before it does, with the
# reason in run.json and the last good state written.
valvefsi_test(NAME mesh/inversion-stop LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/gcl-2d.prm --output-dir ${OUT}/inversion
  --set "Scene/Constants=A=0.6" --set Output/Format=vtu
  --expect-status diverged --expect-message "Jacobian ratio"
  --expect-file fluid_last_good.pvd --expect-file mesh_last_good.pvd)

# Elastic mesh motion under a bump of depth 0.6 pushed into the top of the
# unit square (tests/prm/gcl-elastic-2d.prm). The uniform flow is preserved
# to round-off by every formulation (geometric conservation). With the
# stiffening of the undeformed cells the mesh would invert and the run stops
# at t = 0.8; with J of the cells at the start of each step (compressed cells
# stiffen) it completes with min J/J_ref 0.26, and the total displacement
# returns exactly to zero with the boundary (t = 2). The incremental
# formulation also completes (0.35) but drifts: min J/J_ref 0.93 at t = 2.
valvefsi_test(NAME mesh/stiffening-undeformed-stops LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/gcl-elastic-2d.prm --output-dir ${OUT}/stiffening-undeformed
  --set "Scene/Constants=A=0.6"
  --expect-status diverged --expect-message "Jacobian ratio")
valvefsi_test(NAME mesh/stiffening-current LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/gcl-elastic-2d.prm --output-dir ${OUT}/stiffening-current
  --set "Scene/Constants=A=0.6" --set "Time/End time=2"
  --set "Mesh motion/Stiffening Jacobian=current"
  --check "L2_u_error:0:1e-12:abs:max" --check "L2_p_error:0:1e-12:abs:max"
  --check "min_J:0.6:0.4:abs:min" --check "min_J:1:1e-10:abs" --check "time:2:1e-12")
# The same with the J of the stiffening filtered over the steps (w = 0.5).
valvefsi_test(NAME mesh/stiffening-current-relaxed LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/gcl-elastic-2d.prm --output-dir ${OUT}/stiffening-relaxed
  --set "Scene/Constants=A=0.6" --set "Time/End time=2"
  --set "Mesh motion/Stiffening Jacobian=current"
  --set "Mesh motion/Stiffening relaxation=0.5"
  --check "L2_u_error:0:1e-12:abs:max" --check "L2_p_error:0:1e-12:abs:max"
  --check "min_J:0.6:0.4:abs:min" --check "min_J:1:1e-10:abs" --check "time:2:1e-12")
valvefsi_test(NAME mesh/stiffening-incremental LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/gcl-elastic-2d.prm --output-dir ${OUT}/stiffening-incremental
  --set "Scene/Constants=A=0.6" --set "Time/End time=2"
  --set "Mesh motion/Formulation=incremental"
  --check "L2_u_error:0:1e-12:abs:max" --check "L2_p_error:0:1e-12:abs:max"
  --check "min_J:0.6:0.4:abs:min" --check "time:2:1e-12")
# The matrix reassembled every step on the moved mesh, np = 2 against np = 1.
valvefsi_test(NAME mpi/stiffening-current-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${TPRM}/gcl-elastic-2d.prm
  --set "Scene/Constants=A=0.6" --set "Mesh motion/Stiffening Jacobian=current"
  --output-dir ${OUT}/stiffening-current-np2 --b-np 2 --all 1e-8 --floor 1e-6)
# Distance-based stiffening (d_s / (d + d_s))^q (tests/prm/distance-
# stiffening-2d.prm): the top of the unit square pushed down by 0.3 t, the
# exact J/J_ref at the bottom is 1 + A t (1 + d_s)^q / G(1) = 1 - 0.55 t
# for q = 1, d_s = 0.1 (uniform: 1 - 0.3 t); the Q2 solution is exact.
valvefsi_test(NAME mesh/distance-stiffening LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/distance-stiffening-2d.prm --output-dir ${OUT}/distance-stiffening
  --relation "min_J|1 - 0.55*t|1e-8"
  --check "L2_u_error:0:1e-12:abs:max" --check "time:1:1e-12")
# The default d_s, the size of the smallest moving face (1/8 on refinement 3):
# 1 - 0.3 t 1.125 / 0.625 = 1 - 0.54 t.
valvefsi_test(NAME mesh/distance-stiffening-default-scale LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/distance-stiffening-2d.prm --output-dir ${OUT}/distance-default
  --set "Mesh motion/Distance scale=0"
  --relation "min_J|1 - 0.54*t|1e-8")
# 3D (tests/prm/distance-stiffening-3d.prm: the distance to the triangles
# of the moving faces): the same 1D solution, mesh motion alone.
valvefsi_test(NAME mesh/distance-stiffening-3d LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/distance-stiffening-3d.prm --output-dir ${OUT}/distance-3d
  --relation "min_J|1 - 0.55*t|1e-8" --check "time:1:1e-12")
# The moving faces gathered from both ranks: np = 2 against np = 1.
valvefsi_test(NAME mpi/distance-stiffening-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${TPRM}/distance-stiffening-2d.prm
  --set "Mesh motion/Distance scale=0"
  --output-dir ${OUT}/distance-stiffening-np2 --b-np 2 --all 1e-8 --floor 1e-6)

# --- LV pressure inflow and resistance outflow (Hsu et al. 2015 setup) -----
# The elastic artery (prm/artery-lv-resistance.prm, conforming neo-Hookean
# wall) over its first 10 ms: no fluid crosses the moving lumen, so the
# flow through inflow and outflow balances the rate of the lumen's volume:
# to the coupling and Newton tolerances at rho_inf = 0 (continuity at
# t_{n+1}; observed 8e-9, 13 % before the mesh followed the wall's Newmark
# relations), to O(dt^2) with the scene's rho_inf = 0.5 (observed 6.5e-4).
valvefsi_test(NAME cardio/artery-mass-balance LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/mass_balance.py --exe ${EXE}
  --prm ${PRM}/artery-lv-resistance.prm --output-dir ${OUT}/artery-mass-balance
  --set Output/Format=none --set "Time/End time=0.01"
  --set "Time/Spectral radius=0"
  --flow "Q(inflow)" --flow "Q(outflow)" --tolerance 1e-6)
valvefsi_test(NAME cardio/artery-lv-resistance LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/mass_balance.py --exe ${EXE}
  --prm ${PRM}/artery-lv-resistance.prm --output-dir ${OUT}/artery-lv-resistance
  --set "Time/End time=0.01" --set "Output/Interval=5"
  --flow "Q(inflow)" --flow "Q(outflow)" --tolerance 2e-3)
# One cardiac cycle (0.86 s: ejection, then flow reversal through both ends
# in diastole) with adaptive time steps at refinement 0: the lumen's mass
# balance holds to O(dt^2) over the whole cycle (observed 6.5e-4, as with
# fixed steps of 1e-3), in at most 200 steps where fixed steps of 1e-3 take
# 860 (observed 157; doc/benchmarks/adaptive-artery.md compares the flow
# with the fixed steps: 8e-4 on the outflow's maximum and mean).
valvefsi_test(NAME cardio/artery-cycle-adaptive LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/mass_balance.py --exe ${EXE}
  --prm ${PRM}/artery-lv-resistance.prm --output-dir ${OUT}/artery-cycle-adaptive
  --set Output/Format=none --set "Time/End time=0.86"
  --set "Time/Adaptive time step=true" --set "Time/Error tolerance=1e-2"
  --set "Time/Maximum time step=1e-2"
  --flow "Q(inflow)" --flow "Q(outflow)" --tolerance 2e-3
  --max-steps 200 --end-time 0.86)
# The mean inflow pressure follows the LV table in mmHg x 1333.22 (0.2 %;
# backflow stabilization off at the inflow, where it adds about
# gamma rho (u.n)^2); the outflow pressure follows p0 + R Q (0.1 %).
valvefsi_test(NAME cardio/lv-pressure-inflow LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/pipe-lv-resistance.prm --output-dir ${OUT}/lv-inflow
  --set Output/Format=none
  --set "Fluid/Boundary conditions/inflow/Backflow stabilization=0"
  --series "p_mean(inflow)|${PRM}/data/lv-pressure-one-cycle.csv|p_lv_mmHg|1333.22|2e-3"
  --relation "p_mean(outflow)|106657.6 + 70*col('Q(outflow)')|1e-3")
valvefsi_test(NAME cardio/pipe-lv-resistance LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/pipe-lv-resistance.prm --output-dir ${OUT}/lv-resistance
  --relation "p_mean(outflow)|106657.6 + 70*col('Q(outflow)')|1e-3"
  --expect-file fluid.pvd)

# Second-order time integration of the Windkessel ODE inside the coupled
# step: the capacitor pressure of the condition against the ODE driven by
# the flow rate the fluid delivers, dt = 0.008, 0.004, 0.002: order >= 1.8.
valvefsi_test(NAME outflow/rcr-time-order LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/lumped_outflow.py --exe ${EXE}
  --prm ${TPRM}/pipe-outflow.prm --output-dir ${OUT}/outflow-rcr-order
  --model rcr --pc0 5000 --pd 1000 --capacitor --discrete-flow-rate
  --time-steps 0.008 0.004 0.002 --min-order 1.8 --max-newton 8)
# The mesh-motion CG starts from the projection onto the previous solutions
# (Mesh motion/Projection vectors): the pulsing wall's displacement is one
# shape times a function of time, so after the first solve the projection
# is the solution. Same functionals as the zero initial guess to far below
# the Newton tolerance, with at most a fifth of the CG iterations.
valvefsi_test(NAME mesh/pipe-wall-motion-projection LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${TPRM}/pipe-wall-motion.prm --set "Time/End time=0.25"
  --a-set "Mesh motion/Projection vectors=0"
  --b-set "Mesh motion/Projection vectors=8"
  --output-dir ${OUT}/pipe-wall-motion-projection --all 1e-8 --floor 1e-3
  --counter "mesh motion CG iterations:0.2")
# What a scene builds (--validate; doc/scenes.md): a mesh motion with fixed
# boundaries reports that it solves nothing, a moving one its elastic
# displacement field.
valvefsi_test(NAME scene/report-mesh-motion LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_report.py --exe ${EXE}
  --prm ${TPRM}/pipe-wall-motion.prm
  --set "Mesh motion/Boundary conditions/wall/Type=fixed"
  --expect "mesh motion|static: no boundary moves" --expect "fluid|fixed mesh")
valvefsi_test(NAME scene/report-moving-mesh LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_report.py --exe ${EXE}
  --prm ${TPRM}/pipe-wall-motion.prm
  --expect "mesh motion|elastic displacement"
  --expect "fluid|ALE on the moving mesh" --absent "wall")
# A mesh motion whose boundaries do not move solves nothing, and the fluid
# takes its fixed-mesh path: the same flow rates as the scene without mesh
# motion, to round-off.
valvefsi_test(NAME mesh/static-mesh-motion LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${TPRM}/pipe-wall-motion.prm --set "Time/End time=0.05"
  --a-set "Mesh motion/Boundary conditions/wall/Type=fixed"
  --b-set "Scene/Components=fluid"
  --output-dir ${OUT}/static-mesh-motion
  --column "Q(inflow):1e-12" --column "Q(outflow):1e-12" --floor 1e-3)
# Jacobian update = lagged over one Womersley period (40 steps): the solve
# keeps one Jacobian from step to step (at most 4 assemblies; measured 1,
# against 40 with 'adaptive') and is as accurate as Newton's method with a
# new Jacobian in every step: flow rate and centreline velocity within
# 2.1e-3 of the analytic solution ('adaptive' gives 8.98e-4 and 2.06e-3 on
# this mesh; the bound is the larger plus 2 %).
valvefsi_test(NAME womersley/lagged-jacobian LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/womersley.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley-lagged
  --set "Fluid/Nonlinear solver/Jacobian update=lagged"
  --tolerance 2.1e-3 --max-jacobians 4)

# Jacobian operator = matrix-free over one Womersley period (40 steps):
# GMRES multiplies with the exact Jacobian without a matrix, and the matrix
# is assembled only for the preconditioner (at most 2 assemblies; measured
# 1); as accurate as the assembled Jacobian (bound as above); on 2 ranks the
# same functionals as on 1 to 1e-6 (GMRES tolerance).
valvefsi_test(NAME womersley/matrix-free LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/womersley.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley-matrix-free
  --set "Fluid/Jacobian operator=matrix-free"
  --set "Fluid/Preconditioner matrix=Jacobian"
  --tolerance 2.1e-3 --max-jacobians 2)
valvefsi_test(NAME mpi/womersley-matrix-free-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/womersley.prm
  --set "Fluid/Jacobian operator=matrix-free"
  --set "Fluid/Preconditioner matrix=Jacobian"
  --output-dir ${OUT}/womersley-matrix-free-np2 --b-np 2 --all 1e-6
  --floor 1e-3)
# The same with the preconditioner built from the Q1 iso Q2 matrix (the
# scene's; unit/fluid/q1_iso_q2 checks that matrix against Q1 on the refined
# mesh): the same accuracy; and with hanging nodes (the cells at the inflow
# refined once) on 2 ranks, the functionals of the Q2 Jacobian's
# preconditioner on 1 rank to 1e-6 (GMRES tolerance: the preconditioner
# changes the iterations, not the equations), with Newton to the default
# 1e-8 of the predictor's residual (the scene's 1e-5 leaves the two runs
# 2e-7 apart).
valvefsi_test(NAME womersley/q1-iso-q2 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/womersley.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley-q1-iso-q2
  --set "Fluid/Jacobian operator=matrix-free"
  --set "Fluid/Preconditioner matrix=Q1 iso Q2"
  --tolerance 2.1e-3 --max-jacobians 2)
valvefsi_test(NAME mpi/womersley-q1-iso-q2-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/womersley.prm
  --set "Fluid/Jacobian operator=matrix-free"
  --set "Geometry/Local refinement/Boundaries=inflow"
  --set "Geometry/Local refinement/Boundary steps=1"
  --set "Fluid/Nonlinear solver/Relative tolerance=1e-8"
  --a-set "Fluid/Preconditioner matrix=Jacobian"
  --b-set "Fluid/Preconditioner matrix=Q1 iso Q2"
  --output-dir ${OUT}/womersley-q1-iso-q2-np2 --b-np 2 --all 1e-6
  --floor 1e-3)
# Linear solver/Preconditioner = p-multigrid (no Q2 matrix: the AMG of the
# Q1 Jacobian on the same cells for the coarse correction, then Chebyshev
# smoothing of degree 3 with the matrix-free Q2 Jacobian), one period at
# refinement 1: the accuracy of the Q2 Jacobian's AMG (8.3e-4), one coarse
# assembly (at most 2), and at most 11 GMRES iterations per Newton step
# (measured 8.2; without the coarse correction 21.6); with hanging nodes on 2
# ranks, the functionals of the Q2 Jacobian's preconditioner on 1 rank to
# 1e-6 (GMRES tolerance).
valvefsi_test(NAME womersley/p-multigrid LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/womersley.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley-p-multigrid
  --refinements 1 --set "Fluid/Preconditioner matrix=Jacobian"
  --set "Fluid/Linear solver/Preconditioner=p-multigrid"
  --tolerance 8.3e-4 --max-jacobians 2 --max-gmres-per-newton 11)
# The first schedule (Chebyshev 2 before and after the coarse correction,
# smoothing with the full Jacobian): the same accuracy, at most 15 GMRES
# iterations per Newton step (measured 12.2).
valvefsi_test(NAME womersley/p-multigrid-pre-smoothing LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/womersley.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley-p-multigrid-pre
  --refinements 1 --set "Fluid/Preconditioner matrix=Jacobian"
  --set "Fluid/Linear solver/Preconditioner=p-multigrid"
  --set "Fluid/Linear solver/Chebyshev pre-smoothing degree=2"
  --set "Fluid/Linear solver/Chebyshev degree=2"
  --set "Fluid/Linear solver/Chebyshev second derivatives=true"
  --tolerance 8.3e-4 --max-jacobians 2 --max-gmres-per-newton 15)
# The coarse correction by up to 10 GMRES iterations on the Q1 matrix
# (preconditioned by its AMG; flexible GMRES outside), at refinement 2 where
# the AMG has more than one level: 4 steps from the exact periodic state, the
# same accuracy, at most 18 GMRES iterations per Newton step (measured 16.5;
# one AMG cycle instead needs 21.2).
valvefsi_test(NAME womersley/p-multigrid-coarse-gmres LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/womersley.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley-p-multigrid-coarse
  --refinements 2 --set "Time/Time step=0.0125" --set "Time/End time=0.05"
  --set "Fluid/Preconditioner matrix=Jacobian"
  --set "Fluid/Linear solver/Preconditioner=p-multigrid"
  --set "Fluid/Linear solver/Coarse GMRES iterations=10"
  --tolerance 1e-3 --max-gmres-per-newton 18)
valvefsi_test(NAME mpi/womersley-p-multigrid-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/womersley.prm
  --set "Fluid/Preconditioner matrix=Jacobian"
  --set "Geometry/Local refinement/Boundaries=inflow"
  --set "Geometry/Local refinement/Boundary steps=1"
  --set "Fluid/Nonlinear solver/Relative tolerance=1e-8"
  --b-set "Fluid/Linear solver/Preconditioner=p-multigrid"
  --output-dir ${OUT}/womersley-p-multigrid-np2 --b-np 2 --all 1e-6
  --floor 1e-3)
valvefsi_test(NAME mpi/womersley-p-multigrid-coarse-gmres-np2 LABEL quick NP 2
  COMMAND ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/womersley.prm
  --set "Fluid/Preconditioner matrix=Jacobian"
  --set "Geometry/Local refinement/Boundaries=inflow"
  --set "Geometry/Local refinement/Boundary steps=1"
  --set "Fluid/Nonlinear solver/Relative tolerance=1e-8"
  --b-set "Fluid/Linear solver/Preconditioner=p-multigrid"
  --b-set "Fluid/Linear solver/Coarse GMRES iterations=10"
  --output-dir ${OUT}/womersley-p-multigrid-coarse-np2 --b-np 2 --all 1e-6
  --floor 1e-3)
valvefsi_test(NAME mpi/matrix-free-jacobian-np2 LABEL quick NP 2 COMMAND
  ${VALVEFSI_MPIEXEC} -np 2 $<TARGET_FILE:test_fluid_matrix_free_jacobian>)

# Adaptive time stepping over one Womersley period, started at dt = 0.02 with
# Error tolerance 1e-2: the flow rate and centreline velocity within 4.5e-3
# of the analytic solution (relative to their maxima) in at most 26 steps.
# Fixed steps of 0.05 (20 steps) give 2.2e-3 and 4.1e-3 on this mesh
# (doc/benchmarks/adaptive.md): the bound is the larger of these plus 10 %,
# at 30 % more steps. Measured: 24 steps, 2.1e-3 and 3.7e-3.
valvefsi_test(NAME womersley/adaptive-period LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/womersley.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley-adaptive
  --set "Time/Time step=0.02" --set "Time/Adaptive time step=true"
  --set "Time/Error tolerance=1e-2" --tolerance 4.5e-3 --max-steps 26)
