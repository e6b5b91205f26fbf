# Tests of the immersed coupling of shell and fluid (issue 16): the
# dynamic augmented Lagrangian (DAL) coupling of Hsu et al. 2015, Secs.
# 2.4-2.5, on a closed plate immersed across a square duct
# (prm/immersed-closed-plate.prm).
set(IMMERSED_PRM ${PRM}/immersed-closed-plate.prm)

# --- Closed plate under a steady pressure difference ----------------------
# The pressure jump dp = 10 is carried (p(up) - p(down) within 2 %), the
# leakage through the outlet is below 1 % of the unobstructed duct's flux
# Q0 = 1.6745 (analytic, White, Viscous Fluid Flow, Eq. (3-48)), the
# multiplier reduces the leakage at least 10 times against the penalty
# alone, the leakage decreases under refinement (fluid h and shell h
# halved), fluid and shell forces balance to 1e-12 and every shell point is
# found. Measured: DAL 8.40e-5 (5.0e-5 Q0), penalty alone 3.7e-3 (44 times
# more), refined 4.91e-5.
valvefsi_test(NAME immersed/closed-plate LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/immersed_leakage.py --exe ${EXE}
  --prm ${IMMERSED_PRM} --output-dir ${OUT}/immersed-plate
  --set "Fluid/Linear solver/Solver=direct"
  --penalty-ratio 10
  --refine "Geometry/Generator arguments=8, 8, 16 : 0, 0, -1 : 1, 1, 1.1 : true"
  --refine "Shell/Geometry/Subdivisions=16")

# --- The same on 2 MPI ranks: every point found, np = 2 reproduces np = 1 --
valvefsi_test(NAME immersed/closed-plate-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${IMMERSED_PRM}
  --output-dir ${OUT}/immersed-plate-np2 --b-np 2
  --column "Q(outlet):1e-4" --column "p(up):1e-6" --column "p(down):1e-4"
  --column "immersed multiplier mean:1e-6" --column "immersed fluid force z:1e-6"
  --column "immersed shell force z:1e-6" --column "immersed points outside:0"
  --floor 1e-3)

# --- Stability: 80 mmHg across the closed plate, 1,000 steps of 1e-4 s ----
# Blood viscosity (0.03), the leaflet material, time step and s_shell = 1e6
# of the paper; the pressure is
# applied at t = 0, so the plate rings: its oscillation and the leakage
# through it must not grow, the multiplier must not drift (10 %).
valvefsi_test(NAME immersed/stability-80mmhg LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/immersed_stability.py --exe ${EXE}
  --prm ${IMMERSED_PRM} --output-dir ${OUT}/immersed-stability --steps 1000
  --set "Scene/Constants=dp=106657.6" --set "Time/Time step=1e-4"
  --set "Time/End time=0.1" --set "Fluid/Viscosity=0.03"
  --set "Immersed coupling/Tau_M scaling=1e6" --set "Shell/Output/Energy=true"
  --no-growth "immersed slip flux" --no-growth "Q(outlet)"
  --no-growth "total_energy" --bounded "immersed slip flux"
  --bounded "total_energy")

# --- Bad input: one-line errors, exit 1, nothing written but run.json -----
valvefsi_test(NAME immersed/bad-input LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/immersed_bad_input.py --exe ${EXE}
  --prm ${IMMERSED_PRM} --prm-2d ${CMAKE_CURRENT_SOURCE_DIR}/prm/immersed-2d.prm
  --output-dir ${OUT}/immersed-bad-input)

# --- Moving mesh: the closed plate in a duct whose walls pulse (ALE) ------
# Two periods of the wall motion (tests/prm/immersed-closed-plate-ale.prm):
# the pressure jump stays dp (mean over the last half period within 10 %;
# the wall motion adds a dynamic pressure), the flow through the plate and
# the multiplier do not grow or drift (the last quarter against the first).
valvefsi_test(NAME immersed/closed-plate-ale LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/immersed_stability.py --exe ${EXE}
  --prm ${CMAKE_CURRENT_SOURCE_DIR}/prm/immersed-closed-plate-ale.prm
  --output-dir ${OUT}/immersed-ale --steps 40
  --set "Fluid/Linear solver/Solver=direct" --jump 10:0.1
  --no-growth "immersed slip flux" --bounded "immersed slip flux" --slack 0.1)

# --- Manufactured solution of the coupled problem --------------------------
# A free plate carried by a plug flow with a pressure jump across it
# (tests/prm/immersed-mms-plug.prm): the fluid velocity, pressure and plate
# displacement errors at t = 0.24 (largest jump) decrease with h and dt
# halved. Measured orders (levels 0-1): u 0.63, p 0.54, plate 0.62.
valvefsi_test(NAME immersed/mms-plug LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/immersed_mms.py --exe ${EXE}
  --prm ${CMAKE_CURRENT_SOURCE_DIR}/prm/immersed-mms-plug.prm
  --output-dir ${OUT}/immersed-mms --levels 2 --min-order 0.4)
valvefsi_test(NAME immersed/mms-plug-convergence LABEL long COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/immersed_mms.py --exe ${EXE}
  --prm ${CMAKE_CURRENT_SOURCE_DIR}/prm/immersed-mms-plug.prm
  --output-dir ${OUT}/immersed-mms-long --levels 3 --min-order 0.4)

# --- Several patches and contact on ---------------------------------------
# The plate as two patches joined at x = 0.5 (prm/data/two-half-plates.patch,
# smooth joint) with leaflet contact enabled reproduces the single patch
# (the same discrete plate; the contact search runs in every Newton step).
valvefsi_test(NAME immersed/closed-plate-two-patches LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${IMMERSED_PRM} --output-dir ${OUT}/immersed-plate-two-patches
  --b-set "Shell/Geometry/Source=patch file"
  --b-set "Shell/Geometry/File=data/two-half-plates.patch"
  --b-set "Shell/Geometry/Subdivisions=4, 8"
  --b-set "Shell/Geometry/Merge tolerance=1e-8"
  --b-set "Shell/Boundary conditions/Pinned=0:u0 | 0:v0 | 0:v1 | 1:u1 | 1:v0 | 1:v1"
  --b-set "Shell/Contact/Enabled=true"
  --column "Q(outlet):1e-6" --column "p(up):1e-8"
  --column "immersed multiplier mean:1e-8" --column "immersed force balance:1"
  --floor 1e-3)

# --- A flexible flap: immersed shell against the boundary-fitted solid ----
# The flap of tests/prm/flap-channel-flow.prm (clamped on the channel wall,
# bent by the flow, tip deflection 6 % of its length) as an immersed
# Kirchhoff-Love shell and as a conforming thin solid of the wall module:
# the steady tip displacements agree within 10 % on the coarse mesh
# (h = 0.1, Q2 fluid; measured 0.03253 against 0.03008 at t = 3, 8.1 %)
# and within 5 % on the finer one (h = 0.05, long; measured 0.030051
# against 0.029616 at t = 4, 1.5 %; the conforming tip moves by 1.6 %
# between h = 0.1 and 0.05).
valvefsi_test(NAME immersed/flap-vs-conforming LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/flap_compare.py --exe ${EXE}
  --a-prm ${CMAKE_CURRENT_SOURCE_DIR}/prm/flap-channel-immersed.prm
  --b-prm ${CMAKE_CURRENT_SOURCE_DIR}/prm/flap-channel-conforming.prm
  --a-column tip_uz --b-column "uz(tip)"
  --output-dir ${OUT}/immersed-flap --tolerance 0.1 --settle 0.02)
valvefsi_test(NAME immersed/flap-vs-conforming-fine LABEL long COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/flap_compare.py --exe ${EXE}
  --a-prm ${CMAKE_CURRENT_SOURCE_DIR}/prm/flap-channel-immersed.prm
  --b-prm ${CMAKE_CURRENT_SOURCE_DIR}/prm/flap-channel-conforming.prm
  --a-column tip_uz --b-column "uz(tip)"
  --set "Geometry/Generator arguments=1, 0.1, 1, 2, 0.5, 0.04, 0.05"
  --set "Shell/Geometry/Subdivisions=32, 2" --set "Time/End time=4"
  --output-dir ${OUT}/immersed-flap-fine --tolerance 0.05 --settle 0.02)
