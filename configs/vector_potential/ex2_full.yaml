# Fig 8: PPC + LAC + clamp + damping along the normal. "The LAC yanked the arm from the local equilibrium
# zone and drove it around the obstacle so that u_g was able to sweep it to the target."
#
# Choices the paper leaves open (the same in every ex2_* file; the reasons are given here only):
# band (the fields' boundary-value problems, solved once per process and cached):
#   width 0.3 m     delta. Less than the 0.5 m between the bottom face and the target (the target must lie
#                   outside the band) and wide enough for a smooth deflection (widths 0.25 and 0.4 also go
#                   round when tried).
#   spacing 0.02    grid step of the finite-difference solves: 15 cells across the band (tests/fields shows
#                   second-order convergence; the rectangle fields solve in well under a second).
#   C 1             the Dirichlet value of eqs 6 and 8 (only the unit vectors and V1n/C are used).
#   xi_r (1.5, 0.8) in Gamma_T, the part of Gamma from which u_g sweeps the gripper to the target: the bottom
#                   face, directly above the target. The LAC drives the motion toward the flow line rho_r.
#   xi_n (3.0, 1.2) in Gamma_o, on the top face, to the RIGHT of where the gripper lands (x ~ 2): the cut
#                   rho_n puts the landing point in the piece of the band whose LAC flows left, round the
#                   left end (where the PD helps, see _ex2_base.yaml). xi_n = (2.0, 1.2) behaves the same.
#   clamp_ends      Gamma_o, the trapping part of Gamma: from the left, top and right faces the PPC-only motion
#   (0.6,0.8),      ends on the top face (the PD pushes the gripper up the left face and up/left along the
#   (6.0,0.8)       right face); from the bottom face it goes to the target. So Gamma_o runs between the two
#                   bottom corners over the top. Clamping the top face only, (0.6,1.2)-(6,1.2), left the
#                   gripper unclamped on the left face, outside Gamma', where it stalled for a0 = 2 or for a
#                   narrower band: that is the "stalls instead of going round" failure.
# gains (the PD's task-space force along the way is 0.1-0.7 N):
#   PPC a0 = 1      alpha_1'' of eq 4: the static PPC force at Gamma; at rest the gripper sits where
#                   a0 V2n equals the PD's push into the face (0.1-0.5 N), i.e. in the band, never inside.
#   PPC a1 = 2      alpha_1' = a1 |q'_n| (Example 1's speed term): removes a1 delta / 2 = 0.3 m/s of
#                   approach speed over the band (the gripper lands at ~0.2 m/s). With the damping, a1 = 0
#                   and 5 also go round; WITHOUT it (Fig 9) a1 <= 1 let the gripper through the rectangle
#                   (the clamp pulls it in over the outer half of the band), a1 = 2 does not.
#   clamp a0 = 1    the PPC's a0 (the clamp is a0 (V2n_c - V2n) Q_n; see pfnav/control/harmonic_clamp.py).
#   LAC gain 1.5    alpha_2 of eq 9, with the `inner` profile of the Example-2 text ("an LAC ... between
#                   Gamma and Gamma' with a strength that is set to zero at Gamma'"). The smallest gain that
#                   goes round was between 0.5 and 0.6 (at 0.5 the gripper stalls at the top-left corner,
#                   where the PD pushes up and right); 1.5 is about 2.5x that, and reaches the target sooner.
#   damping 2       b of u_d = -b V2n (q'^T Q_n) Q_n (N s/m): about the PD's kd = 3, across the band.
extends: _ex2_base.yaml
description: PPC + LAC + clamp + normal damping; the gripper goes round the rectangle to the target.
controller:
  terms:
    - {type: pd_goal, name: goal, kp: 0.5, kd: 3.0, space: joint}
    - type: harmonic_ppc
      name: ppc
      band: &band {width: 0.3, spacing: 0.02, C: 1.0, xi_r: [1.5, 0.8], xi_n: [3.0, 1.2],
                   clamp_ends: [[0.6, 0.8], [6.0, 0.8]]}
      a0: 1.0
      a1: 2.0
    - {type: harmonic_lac, name: lac, band: *band, gain: 1.5, profile: inner}
    - {type: harmonic_clamp, name: clamp, band: *band, a0: 1.0}
    - {type: normal_damping, name: damping, band: *band, gain: 2.0}
figures:
  - type: workspace_path
    id: fig8
    caption: "Figure-8 PPC+LAC+Clamp+Damping controls"
    torques: true
expect:
  - metric: collided
    op: eq
    value: false
    claim: "Fig 8: no penetration of the rectangle"
    figure: fig8
  - metric: state_min.x
    op: lt
    value: 0.6
    claim: "Fig 8: the LAC drives the gripper round the obstacle (past its left end, x < 0.6)"
    figure: fig8
  - metric: final_goal_error
    op: le
    value: 0.01
    claim: "Fig 8: u_g sweeps the gripper to the target (final error <= 1 cm)"
    figure: fig8
