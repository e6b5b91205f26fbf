# Tests of the Kirchhoff-Love shell module (issue 5). The module's basis and
# tangents are checked by unit/shell/basis and unit/shell/tangent; the scenes
# below compare with the published values of ../shared/REFERENCES.md, which
# are copied here with their sources.
set(SHELL_TOOL ${Python3_EXECUTABLE} ${TOOLS}/shell_convergence.py --exe ${EXE})
set(SCENE_TOOL ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE})

# --- Scordelis-Lo roof, linear (converged Kirchhoff-Love value 0.3006) -----
# Quarter model, N x N elements (the full roof's 2N x 2N): monotone
# convergence and the finest mesh within 1 %. Measured: quadratic 0.242953,
# 0.296146, 0.300264; cubic 0.300071, 0.300584, 0.300592 (the peer's full
# roof N = 16 / 32 cubic: 0.300584 / 0.3005923).
valvefsi_test(NAME shell/scordelis-lo-p2 LABEL quick COMMAND ${SHELL_TOOL}
  --prm ${PRM}/shell-scordelis-lo.prm --output-dir ${OUT}/shell-sl-p2
  --set "Shell/Geometry/Degree elevation=0, 1" --set Output/Format=none
  --vary Shell/Geometry/Subdivisions --values 4 8 16
  --column A_uz --scale -1 --reference 0.3006 --tolerance 0.01)
valvefsi_test(NAME shell/scordelis-lo-p3 LABEL quick COMMAND ${SHELL_TOOL}
  --prm ${PRM}/shell-scordelis-lo.prm --output-dir ${OUT}/shell-sl-p3
  --set "Shell/Geometry/Degree elevation=1, 2" --set Output/Format=none
  --vary Shell/Geometry/Subdivisions --values 4 8 16
  --column A_uz --scale -1 --reference 0.3006 --tolerance 0.01)

# --- Pinched hemisphere with hole, linear (0.0924; 0.093-0.094 quoted) -----
# Cubic NURBS, 4, 8, 16 elements per direction: monotone and within 2 %
# (measured 0.03954, 0.09067, 0.09343).
valvefsi_test(NAME shell/pinched-hemisphere LABEL quick COMMAND ${SHELL_TOOL}
  --prm ${PRM}/shell-pinched-hemisphere.prm --output-dir ${OUT}/shell-hemi
  --set Output/Format=none
  --vary Shell/Geometry/Subdivisions --values 4 8 16
  --column A_ux --reference 0.0924 --tolerance 0.02)

# --- Large deformation (Sze, Liu & Lo, FEAD 40, 2004) ----------------------
# Cantilever under end shear: tip (-U, W) at P/P_max = 0.25, 0.5, 0.75, 1
# = (0.563, 3.015), (1.604, 4.933), (2.541, 6.031), (3.286, 6.698), 1.5 %.
valvefsi_test(NAME shell/sze-cantilever LABEL quick COMMAND ${SCENE_TOOL}
  --prm ${PRM}/shell-sze-cantilever.prm --output-dir ${OUT}/shell-sze
  --expect-file shell.pvd --expect-file shell-00004.vtu
  --check "A_ux:-0.563:0.015:rel:at=0.25" --check "A_uz:3.015:0.015:rel:at=0.25"
  --check "A_ux:-1.604:0.015:rel:at=0.5" --check "A_uz:4.933:0.015:rel:at=0.5"
  --check "A_ux:-2.541:0.015:rel:at=0.75" --check "A_uz:6.031:0.015:rel:at=0.75"
  --check "A_ux:-3.286:0.015:rel:at=1" --check "A_uz:6.698:0.015:rel:at=1")
# Roll-up by an end moment: exact tip -U = L (1 - sin th / th),
# W = L (1 - cos th)/th, th = 2 pi t, L = 12, within 1 % at th = pi/2, pi,
# 2 pi (at 2 pi, W = 0: |W| <= 0.01 L). The maximum in-plane principal
# strain on the stretched face is h/2 times the curvature th/L (1 %;
# measured +0.76 % at 2 pi, -0.09 % with cubics).
valvefsi_test(NAME shell/roll-up LABEL quick COMMAND ${SCENE_TOOL}
  --prm ${PRM}/shell-roll-up.prm --output-dir ${OUT}/shell-roll
  --set Output/Format=none
  --check "A_ux:-4.360563:0.01:rel:at=0.25" --check "A_uz:7.639437:0.01:rel:at=0.25"
  --check "A_ux:-12:0.01:rel:at=0.5" --check "A_uz:7.639437:0.01:rel:at=0.5"
  --check "A_ux:-12:0.01:rel:at=1" --check "A_uz:0:0.12:abs:at=1"
  --check "shell_mipe_bottom:0.00654498:0.01:rel:at=0.25"
  --check "shell_mipe_bottom:0.01308997:0.01:rel:at=0.5"
  --check "shell_mipe_bottom:0.02617994:0.01:rel:at=1")
# Pinched hemisphere, P_max = 400: radial displacements of the outward- and
# inward-loaded points at P/P_max = 0.25, 0.5, 0.75, 1: (2.596, 3.833),
# (3.406, 5.902), (3.816, 7.234), (4.067, 8.178), 3 %.
valvefsi_test(NAME shell/hemisphere-nonlinear LABEL quick COMMAND ${SCENE_TOOL}
  --prm ${PRM}/shell-hemisphere-nonlinear.prm --output-dir ${OUT}/shell-hemi-nl
  --set Output/Format=none
  --check "A_ux:2.596:0.03:rel:at=0.25" --check "B_uy:-3.833:0.03:rel:at=0.25"
  --check "A_ux:3.406:0.03:rel:at=0.5" --check "B_uy:-5.902:0.03:rel:at=0.5"
  --check "A_ux:3.816:0.03:rel:at=0.75" --check "B_uy:-7.234:0.03:rel:at=0.75"
  --check "A_ux:4.067:0.03:rel:at=1" --check "B_uy:-8.178:0.03:rel:at=1")

# --- Dynamics -------------------------------------------------------------
# Clamped square plate, first frequency 35.985 sqrt(D/(rho h))/(2 pi a^2)
# = 54.806 (Leissa 1969) within 1 % (zero crossings over five periods; the
# mean and amplitude are only sanity checks of the released shape).
valvefsi_test(NAME shell/plate-frequency LABEL quick COMMAND ${SCENE_TOOL}
  --prm ${PRM}/shell-plate-vibration.prm --output-dir ${OUT}/shell-plate
  --set Output/Format=none
  --oscillation "C_uz|0|0|4e-3|54.806|0.05,0.2,0.01")
# rho_inf = 1 over 100 steps: kinetic + strain energy constant to 1e-6
# (exact for the linear problem with a consistent initial acceleration).
valvefsi_test(NAME shell/plate-energy LABEL quick COMMAND ${SCENE_TOOL}
  --prm ${PRM}/shell-plate-vibration.prm --output-dir ${OUT}/shell-plate-energy
  --set Output/Format=none --set "Time/End time=0.01824"
  --constant "total_energy|1e-6")

# --- Lee-Sacks (incompressible, plane stress) against the closed form -----
# psi = c0/2 (I1-3) + c1/2 (exp(c2 (I1-3)^2) - 1), c0 = 67.6, c1 = 13.2,
# c2 = 38.6, h = 0.01; lambda = 1 + 0.3 t. Uniaxial: I1 = l^2 + 2/l,
# P11 = 2 psi' (l - l^-2), lateral stretch l^-1/2; equibiaxial:
# I1 = 2 l^2 + l^-4, P11 = 2 psi' (l - l^-5) with l = 1 + 0.15 t. Reaction
# = P11 h, 1e-8. The uniaxial case also checks the maximum in-plane
# principal Green-Lagrange strain (l^2 - 1)/2.
valvefsi_test(NAME shell/lee-sacks-uniaxial LABEL quick COMMAND ${SCENE_TOOL}
  --prm ${PRM}/shell-lee-sacks-stretch.prm --output-dir ${OUT}/shell-ls-uni
  --relation "right_Rx|2*(33.8+13.2*38.6*((1+0.3*t)**2+2/(1+0.3*t)-3)*exp(38.6*((1+0.3*t)**2+2/(1+0.3*t)-3)**2))*((1+0.3*t)-(1+0.3*t)**-2)*0.01|1e-8"
  --relation "C_uy|(1+0.3*t)**-0.5-1|1e-8"
  --relation "shell_mipe_top|0.5*((1+0.3*t)**2-1)|1e-8")
valvefsi_test(NAME shell/lee-sacks-equibiaxial LABEL quick COMMAND ${SCENE_TOOL}
  --prm ${PRM}/shell-lee-sacks-stretch.prm --output-dir ${OUT}/shell-ls-bi
  --set "Shell/Boundary conditions/Fixed components=0:u0:xz | 0:v0:yz"
  --set "Shell/Boundary conditions/Prescribed displacement=0:u1:x = 0.15*t | 0:v1:y = 0.15*t"
  --relation "right_Rx|2*(33.8+13.2*38.6*(2*(1+0.15*t)**2+(1+0.15*t)**-4-3)*exp(38.6*(2*(1+0.15*t)**2+(1+0.15*t)**-4-3)**2))*((1+0.15*t)-(1+0.15*t)**-5)*0.01|1e-8"
  --relation "top_Ry|2*(33.8+13.2*38.6*(2*(1+0.15*t)**2+(1+0.15*t)**-4-3)*exp(38.6*(2*(1+0.15*t)**2+(1+0.15*t)**-4-3)**2))*((1+0.15*t)-(1+0.15*t)**-5)*0.01|1e-8")

# --- Contact ----------------------------------------------------------------
# Two plates pressed together by a pressure t: the contact force on the top
# plate equals the load t (area 1) to 1e-6, the plates never interpenetrate
# and the penetration into the contact layer r_c - d stays below 20 % of
# r_c = 0.021 (d >= 0.0168).
valvefsi_test(NAME shell/contact-plates LABEL quick COMMAND ${SCENE_TOOL}
  --prm ${PRM}/shell-contact-plates.prm --output-dir ${OUT}/shell-contact
  --set Output/Format=none
  --relation "contact_force_1_z|t|1e-6" --relation "contact_force_0_z|-t|1e-6"
  --check "contact_min_distance:0.0168:0:ge:min")
# Three leaflets closing under pressure: at t = 0.2 the free-edge midpoint
# of leaflet 1 (initially at (-1, 0, 1.5)) is within 0.1 of the axis
# (u_x >= 0.9) and on the symmetry plane y = 0 (|u_y| <= 0.01), the leaflets
# touch (contact points >= 1), and the signed distance of every contact
# point stays positive over the whole closing (no interpenetration).
valvefsi_test(NAME shell/three-leaflets LABEL quick COMMAND ${SCENE_TOOL}
  --prm ${PRM}/shell-three-leaflets.prm --output-dir ${OUT}/shell-leaflets
  --set Output/Format=none
  --check "F1_ux:0.9:0:ge:last" --check "F1_uy:0:0.01:abs:last"
  --check "contact_points:1:0:ge:last" --check "contact_min_distance:0:0:ge:min")

# --- MPI: the shell is replicated on every rank; np = 2 gives np = 1 -------
valvefsi_test(NAME mpi/shell-contact-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${PRM}/shell-contact-plates.prm --output-dir ${OUT}/shell-contact-np2
  --set Output/Format=none --b-np 2 --all 1e-10)

# --- Bad input: one-line errors naming the file, section and entry --------
valvefsi_test(NAME input/shell-bad-input LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/shell_bad_input.py --exe ${EXE}
  --prm ${PRM}/shell-sze-cantilever.prm)

# --- Multi-patch joints ----------------------------------------------------
# The Sze cantilever as two merged patches with a smooth joint at x = 5
# (prm/data/two-strips.patch, 16 x 2 elements each) spans the same C1 space
# as one patch of 32 x 2: the tip agrees to 1e-9 (measured: to all 12
# printed digits). With 'Patch joints = hinge' the joint is a mechanism and
# the run stops as diverged.
valvefsi_test(NAME shell/smooth-joint LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${PRM}/shell-sze-cantilever.prm --output-dir ${OUT}/shell-joint
  --set Output/Format=none --b-prm ${TPRM}/shell-sze-two-strips.prm
  --column A_ux:1e-9 --column A_uz:1e-9)
# Gravity rho h g equals the same surface load (Scordelis-Lo: rho = 360,
# h = 0.25, g = 1): 1e-12.
valvefsi_test(NAME shell/gravity-load LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${PRM}/shell-scordelis-lo.prm --output-dir ${OUT}/shell-gravity
  --set Output/Format=none --b-prm ${TPRM}/shell-scordelis-gravity.prm
  --column A_ux:1e-12 --column A_uz:1e-12)
# The quarter roof read from a tIGAr smesh file (prm/data/smesh-roof.1.txt,
# the generator's exact NURBS written in that format) gives the generator's
# result: 1e-12.
valvefsi_test(NAME shell/smesh-input LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${PRM}/shell-scordelis-lo.prm --output-dir ${OUT}/shell-smesh
  --set Output/Format=none --b-prm ${TPRM}/shell-scordelis-smesh.prm
  --column A_ux:1e-12 --column A_uz:1e-12)
# A hinge joint makes the two-patch cantilever a mechanism: the run must
# stop as diverged (exit code 2) and write its last good state.
valvefsi_test(NAME shell/hinge-joint-diverges LABEL quick COMMAND ${SCENE_TOOL}
  --prm ${TPRM}/shell-sze-two-strips.prm --output-dir ${OUT}/shell-hinge
  --set "Shell/Geometry/Patch joints=hinge"
  --expect-status diverged --expect-exit-code 2
  --expect-file shell_last_good.pvd --expect-message "did not converge")
