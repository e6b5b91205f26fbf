# Tests of the wall issue, part 1: the hyperelastic solid alone.
# (The element and material tangents are checked by unit/wall/tangent.)

# --- Manufactured displacement with body force (contrib/mms/solid_mms.py) --
# Required: L2(d) >= k + 1 - 0.2, H1(d) >= k - 0.2.
valvefsi_test(NAME mms/solid-neo-hookean-2d-q2 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/solid-mms-nh-2d.prm --set Wall/Degree=2
  --output-dir ${OUT}/solid-mms-nh-q2
  --vary "Geometry/Global refinement" --values 2 3 4 5
  --order L2_d_error:2.8 --order H1_d_error:1.8)
valvefsi_test(NAME mms/solid-neo-hookean-2d-q1 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/solid-mms-nh-2d.prm --set Wall/Degree=1
  --output-dir ${OUT}/solid-mms-nh-q1
  --vary "Geometry/Global refinement" --values 3 4 5 6
  --order L2_d_error:1.8 --order H1_d_error:0.8)
valvefsi_test(NAME mms/solid-stvk-2d-q2 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/solid-mms-svk-2d.prm --set Wall/Degree=2
  --output-dir ${OUT}/solid-mms-svk-q2
  --vary "Geometry/Global refinement" --values 2 3 4 5
  --order L2_d_error:2.8 --order H1_d_error:1.8)

# --- Turek & Hron (2006) CSM benchmarks (values in ../shared/REFERENCES.md) -
# CSM1 (static): u_x(A) = -7.187e-3, u_y(A) = -66.10e-3, within 1 %.
valvefsi_test(NAME csm/turek-hron-csm1 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-csm1.prm --output-dir ${OUT}/csm1
  --check "ux(A):-7.187e-3:0.01" --check "uy(A):-66.10e-3:0.01"
  --expect-file wall.pvd)
valvefsi_test(NAME csm/turek-hron-csm1-fine LABEL long COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-csm1.prm --output-dir ${OUT}/csm1-fine
  --set "Geometry/Global refinement=3" --set Output/Format=none
  --check "ux(A):-7.187e-3:0.01" --check "uy(A):-66.10e-3:0.01")
# CSM3 (dynamic): u_x(A) = -14.305e-3 +- 14.305e-3, u_y(A) = -63.607e-3
# +- 65.160e-3, frequency 1.0995; mean and amplitude within 3 % of the
# amplitude, frequency within 3 %. Quick: the coarse mesh over 4 s (3
# periods); long: refinement 2, dt = 0.002 over 10 s (measured: u_x mean
# and amplitude 2.8 % off, u_y 1.8 % / 0.12 %, frequency 0.6 %; the flag's
# clamped end is straight here, not the cylinder's arc).
valvefsi_test(NAME csm/turek-hron-csm3 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-csm3.prm --output-dir ${OUT}/csm3
  --set "Geometry/Global refinement=0" --set "Time/End time=4"
  --set Output/Format=none
  --oscillation "ux(A)|0|-14.305e-3|14.305e-3|1.0995|0.03"
  --oscillation "uy(A)|0|-63.607e-3|65.160e-3|1.0995|0.03")
valvefsi_test(NAME csm/turek-hron-csm3-fine LABEL long COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-csm3.prm --output-dir ${OUT}/csm3-fine
  --set "Geometry/Global refinement=2" --set "Time/Time step=0.002"
  --set Output/Format=none
  --oscillation "ux(A)|0|-14.305e-3|14.305e-3|1.0995|0.03"
  --oscillation "uy(A)|0|-63.607e-3|65.160e-3|1.0995|0.03")

# --- Energy and parallel consistency ---------------------------------------
# Undamped free vibration with rho_inf = 1: the energy must not grow
# (trapezoidal rule; exact conservation for the linear part).
valvefsi_test(NAME wall/free-vibration-energy LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/flag-free-vibration.prm --output-dir ${OUT}/free-vibration
  --no-growth "energy|1e-6")
valvefsi_test(NAME wall/free-vibration-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${TPRM}/flag-free-vibration.prm
  --output-dir ${OUT}/free-vibration-np2 --b-np 2 --all 1e-8 --floor 1e-6)
valvefsi_test(NAME csm/turek-hron-csm1-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/turek-hron-csm1.prm
  --set Output/Format=none
  --output-dir ${OUT}/csm1-np2 --b-np 2 --all 1e-8 --floor 1e-6)

# --- Conforming fluid-wall FSI (one velocity field, Hsu et al. 2015) -------
# Thick-walled tube under a static internal pressure: radial displacement
# against the Lame solution (small strain, plane strain), < 2 % at the
# inner, middle (at 45 degrees: u_r(1.15)/sqrt(2) = 2.5706e-4 per
# component) and outer radius.
valvefsi_test(NAME fsi/lame-tube LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/lame-tube.prm --output-dir ${OUT}/lame-tube
  --check "ux(inner):3.9377e-4:0.02" --check "ux(outer):3.4290e-4:0.02"
  --check "ux(diagonal):2.5706e-4:0.02" --check "uy(diagonal):2.5706e-4:0.02")
# np = 2 against np = 1 (a shorter run).
valvefsi_test(NAME fsi/lame-tube-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${TPRM}/lame-tube.prm
  --set "Time/End time=0.02"
  --output-dir ${OUT}/lame-tube-np2 --b-np 2 --all 1e-6 --floor 1e-5)
# The tube's fluid volume balances the flow through its ends (rho_inf = 0,
# the mesh motion iterated with the fluid-wall solve to 1e-8: to the solver
# tolerances, observed 1.6e-9; 2.2e-5 with the scene's one pass, which
# leaves the mesh one solve behind the wall; 30 % off before the mesh
# velocity on the wall followed the wall's Newmark relations). --validate reports the pressure
# unknowns of no fluid cell held at zero: Q2, 2 wall cells across, 4 node
# layers off the lumen x 16 nodes around x 5 along = 320.
valvefsi_test(NAME fsi/lame-tube-mass-balance LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/mass_balance.py --exe ${EXE}
  --prm ${TPRM}/lame-tube.prm --output-dir ${OUT}/lame-tube-mass-balance
  --set "Time/End time=0.01" --set "Time/Spectral radius=0"
  --set "Fluid/Functionals/Flow rate boundaries=inflow, outflow"
  --set "Scene/Coupling/Iterations=10" --set "Scene/Coupling/Tolerance=1e-8"
  --flow "Q(inflow)" --flow "Q(outflow)" --tolerance 1e-6)
valvefsi_test(NAME scene/report-conforming-wall LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_report.py --exe ${EXE}
  --prm ${TPRM}/lame-tube.prm
  --expect "fluid|320 unknowns of no fluid cell"
  --expect "wall|no DoFs of its own"
  --expect "mesh motion|following the wall")
# The same conforming fluid-wall-mesh scene on a mesh file: --write-mesh
# writes the generated tube (with its wall's material id and the boundary
# ids of inflow, outflow, outer surface and rings), then the fully
# distributed triangulation on 2 ranks (rank 0 reads and partitions) runs
# it as the p4est path on one rank does, to 1e-8.
valvefsi_test(NAME mesh/write-mesh-lame-tube LABEL quick COMMAND
  ${EXE} --write-mesh ${OUT}/lame-tube.msh ${TPRM}/lame-tube.prm)
set_tests_properties(mesh/write-mesh-lame-tube PROPERTIES
  FIXTURES_SETUP lame_tube_mesh)
valvefsi_test(NAME mpi/lame-tube-fully-distributed-np2 LABEL quick NP 2
  COMMAND ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${TPRM}/lame-tube.prm
  --set "Time/End time=0.02" --set "Geometry/Source=file"
  --set "Geometry/Mesh file=${OUT}/lame-tube.msh"
  --set "Geometry/Boundary names=inflow:0, outflow:1, outer:2, ring:3"
  --output-dir ${OUT}/lame-tube-fd-np2 --b-np 2
  --b-set "Geometry/Triangulation=fully distributed"
  --all 1e-8 --floor 1e-5)
set_tests_properties(mpi/lame-tube-fully-distributed-np2 PROPERTIES
  FIXTURES_REQUIRED lame_tube_mesh)
# Strong added mass (rho_s = rho_f, thin wall, dt = 1e-4): completes, the
# coupled residual reaches 1e-6 of the predictor's in at most 5 passes at
# every step, and the wall's radial displacement stays below twice the
# static thin-wall value P R^2 / (E h) = 0.0235.
valvefsi_test(NAME fsi/added-mass LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/artery-added-mass.prm --output-dir ${OUT}/added-mass
  --check "coupling_passes:0:5:abs:max"
  --check "coupling_residual:0:1e-6:abs:max"
  --check "ux(inlet):0:0.047:abs:absmax"
  --check "ux(middle):0:0.047:abs:absmax")
# Rigid-wall switch: the same scene without the wall runs the fluid alone
# in the lumen and allocates nothing for the wall or the mesh motion.
valvefsi_test(NAME fsi/rigid-wall-switch LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/artery-added-mass.prm --output-dir ${OUT}/rigid-wall
  --set "Scene/Components=fluid" --set "Time/End time=0.001"
  --expect-no-dofs wall --expect-no-dofs "mesh motion"
  --check "Q(inflow):0:1e30:abs")

# --- Turek & Hron (2006) FSI benchmarks (../shared/REFERENCES.md) ----------
# FSI1, steady (reached in time): u_x(A) = 0.0227e-3, u_y(A) = 0.8209e-3,
# drag 14.295, lift 0.7638 on cylinder + flag. Quick: refinement 1 (measured
# 5.7 %, 1.7 %, 2.1 %, 2.6 %; tolerances for that mesh); long: refinement 3
# within the issue's 2 % (measured 0.86 %, 0.22 %, 0.14 %, 0.20 %;
# refinement 2: 2.3 %, 0.49 %, 0.34 %, 0.38 %).
valvefsi_test(NAME fsi/turek-hron-fsi1 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-fsi1.prm --output-dir ${OUT}/fsi1
  --set Output/Format=none
  --check "ux(A):0.0227e-3:0.07" --check "uy(A):0.8209e-3:0.025"
  --check "drag(cylinder+interface):14.295:0.025"
  --check "lift(cylinder+interface):0.7638:0.035")
valvefsi_test(NAME fsi/turek-hron-fsi1-fine LABEL long COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-fsi1.prm --output-dir ${OUT}/fsi1-fine
  --set Output/Format=none --set "Geometry/Global refinement=3"
  --check "ux(A):0.0227e-3:0.02" --check "uy(A):0.8209e-3:0.02"
  --check "drag(cylinder+interface):14.295:0.02"
  --check "lift(cylinder+interface):0.7638:0.02")
# Only the flag's cells refined once more: every fluid-wall interface face is
# a hanging face (coarse fluid, fine wall). The wall's motion must reach the
# masters on the fluid side (mesh motion, displacement at A) and the reaction
# force must be summed at them: the same values as on the unrefined mesh
# (measured 5.8 %, 2.2 %, 2.1 %, 2.4 %; before, the force lost 17 % / 52 %).
valvefsi_test(NAME fsi/turek-hron-fsi1-hanging-nodes LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-fsi1.prm --output-dir ${OUT}/fsi1-hanging
  --set Output/Format=none
  --set "Geometry/Local refinement/Region=(x<0.6)*(x>0.26)*(y>0.19)*(y<0.21)"
  --set "Geometry/Local refinement/Region steps=1"
  --check "ux(A):0.0227e-3:0.07" --check "uy(A):0.8209e-3:0.025"
  --check "drag(cylinder+interface):14.295:0.025"
  --check "lift(cylinder+interface):0.7638:0.035")
valvefsi_test(NAME fsi/turek-hron-fsi1-hanging-nodes-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/turek-hron-fsi1.prm
  --set Output/Format=none --set "Time/End time=1"
  --set "Geometry/Local refinement/Region=(x<0.6)*(x>0.26)*(y>0.19)*(y<0.21)"
  --set "Geometry/Local refinement/Region steps=1"
  --output-dir ${OUT}/fsi1-hanging-np2 --b-np 2 --all 1e-6 --floor 1e-6)
valvefsi_test(NAME fsi/turek-hron-fsi1-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/turek-hron-fsi1.prm
  --set Output/Format=none --set "Time/End time=1"
  --output-dir ${OUT}/fsi1-np2 --b-np 2 --all 1e-6 --floor 1e-6)

# --- Fixed wall regions (where a valve's stent is sutured) -----------------
# The CSM1 flag held by a region (its clamped end, x < 0.249) instead of a
# boundary condition: the same Turek-Hron values.
valvefsi_test(NAME wall/fixed-region-csm1 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-csm1.prm --output-dir ${OUT}/fixed-region-csm1
  --set "Wall/Fixed region=x < 0.249 ? 1 : -1"
  --set "Wall/Boundary conditions/clamped/Type=free" --set Output/Format=none
  --check "ux(A):-7.187e-3:0.01" --check "uy(A):-66.10e-3:0.01")
# The artery of fsi/added-mass with the band |z - 1.5| < 0.2 of its wall held:
# no displacement there (exactly), the inlet still moves (free run: 0.0155).
valvefsi_test(NAME fsi/fixed-region-artery LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/artery-added-mass.prm --output-dir ${OUT}/fixed-region-artery
  --set "Wall/Fixed region=abs(z - 1.5) < 0.2 ? 1 : -1"
  --check "ux(middle):0:1e-12:abs:absmax"
  --check "ux(inlet):0.0155:0.25:rel:absmax")

# FSI2 (periodic, rho_s/rho_f = 10; Turek & Hron 2006: u_y(A) = 1.23e-3
# +- 80.6e-3 [2.0], lift = 0.88 +- 234.2 [2.0]). The scene kicks the flag
# (body force 10 for 2.2 < t < 2.3) so the oscillation starts at half its
# final amplitude instead of growing out of the wake for 15 s.
# Quick: refinement 1 without the scene's band (5,800 DoFs), the first
# period after the kick (2.5 <= t <= 3.6):
# the frequency of u_y(A) and of the lift within 5 % of 2.0 (measured 2.018
# and 1.979); the flag swings at least 40 % / 30 % of the reference amplitude
# (measured 0.0440, 98.8: the oscillation is still growing). The lift still
# carries the decaying 2 dt wiggle of the kick at t = 2.5, which the
# frequency count skips (hysteresis of a quarter amplitude).
valvefsi_test(NAME fsi/turek-hron-fsi2-first-period LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-fsi2.prm --output-dir ${OUT}/fsi2-first-period
  --set Output/Format=none --set "Time/End time=3.6"
  --set "Geometry/Local refinement/Region steps=0"
  --oscillation "uy(A)|2.5:3.6|1.23e-3|80.6e-3|2.0|100,0.6,0.05"
  --oscillation "lift(cylinder+interface)|2.5:3.6|0.88|234.2|2.0|100,0.7,0.05")
# The scene's band (hanging faces in the fluid; Region steps = 1: the band
# and the layer refined once) with its mesh motion (current-cell and
# distance stiffening, the flag's faces gathered from both ranks) through
# the kick on refinement 0: np = 2 against np = 1.
valvefsi_test(NAME fsi/turek-hron-fsi2-band-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/turek-hron-fsi2.prm
  --set Output/Format=none --set "Time/End time=2.6"
  --set "Geometry/Global refinement=0"
  --set "Geometry/Local refinement/Region steps=1"
  --output-dir ${OUT}/fsi2-band-np2 --b-np 2 --all 1e-6 --floor 1e-6)
# The split stiffening (J0/J_ref)^chi_size (J_ref/J)^chi of Mesh motion/
# Size exponent is the plain (J0/J)^chi for chi_size = chi: the FSI2 flag
# on refinement 0 without the band to t = 1, the same to round-off.
valvefsi_test(NAME mesh/size-exponent-identity LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${PRM}/turek-hron-fsi2.prm
  --set Output/Format=none --set "Time/End time=1"
  --set "Geometry/Global refinement=0"
  --set "Geometry/Local refinement/Region steps=0"
  --set "Mesh motion/Stiffening exponent=2"
  --a-set "Mesh motion/Size exponent=-1" --b-set "Mesh motion/Size exponent=2"
  --output-dir ${OUT}/size-exponent-identity --all 1e-9 --floor 1e-9)
# Long: the scene (refinement 1, the band and the layer around the flag,
# distance-stiffened mesh motion; 23,370 DoFs) to t = 7.5, the limit cycle
# over t >= 5 (four periods): mean (relative to the amplitude), amplitude
# and frequency of u_y(A) and of the lift within 5 % of the reference
# (issue requirement). About 1 h. Measured: u_y(A) 1.43e-3 +- 82.18e-3
# [1.964], lift 1.08 +- 243.4 [1.965]: +2.0 % / -1.8 % and +3.9 % / -1.7 %.
valvefsi_test(NAME fsi/turek-hron-fsi2 LABEL long COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-fsi2.prm --output-dir ${OUT}/fsi2
  --set Output/Format=none --set "Time/End time=7.5"
  --oscillation "uy(A)|5|1.23e-3|80.6e-3|2.0|0.05"
  --oscillation "lift(cylinder+interface)|5|0.88|234.2|2.0|0.05")

# Wall/Linear solver/Preconditioner = auto resolves as documented (AMG for a
# transient run, not LU; unit/linear_algebra/preconditioner_auto checks the
# rule): GMRES with it gives the direct solver's free vibration to 1e-6.
valvefsi_test(NAME wall/preconditioner-auto LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${TPRM}/flag-free-vibration.prm --set "Time/End time=0.2"
  --b-set "Wall/Linear solver/Solver=gmres"
  --b-set "Wall/Linear solver/Relative tolerance=1e-10"
  --b-set "Wall/Linear solver/Adaptive tolerance=false"
  --output-dir ${OUT}/wall-preconditioner-auto --all 1e-6 --floor 1e-6)
