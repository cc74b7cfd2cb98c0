# Fig 8: PPC + LAC + clamp + damping along the normal. "The LAC yanked the arm from the local equilibrium
# zone and drove it around the obstacle so that u_g was able to sweep it to the target."
#
# Choices the paper leaves open (the same in every ex2_* file; the reasons are given here only):
# band (the fields' boundary-value problems, solved once per process and cached):
#   width 0.3 m     delta. Less than the 1.1 m between the bottom face and the target (the target must lie
#                   outside the band) and wide enough for a smooth deflection. Widths 0.25-0.35 give all
#                   five behaviours with the gains below; at 0.4 Fig 10's landing stays outside Gamma'.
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
# gains (the PD's task-space force along the way is 0.1-0.8 N):
#   PPC a0 = 1      alpha_1'' of eq 4: the static PPC force at Gamma; at rest the gripper sits where
#                   a0 V2n equals the PD's push into the face (0.1-0.5 N here), i.e. in the band, never
#                   inside. a0 must beat u_g's largest push into the face for EVERY target of the target
#                   sweep: with a1 = 1.5, LAC gain 2, a0 = 0.9 let 3 of its 200 targets through the
#                   rectangle, 0.8 let 8, 0.7 let 15 and 0.6 let 39 (at 0.6 those near x = 3.5-3.9 went
#                   straight through); a0 = 1 lets none.
#   PPC a1 = 2.5    alpha_1' = a1 |q'_n| (Example 1's speed term): brakes the landing. Bounded on both
#                   sides (see below): WITHOUT the damping (Fig 9) the clamp pulls the gripper in over the
#                   outer half of the band and a1 <= 1.75 let it through the rectangle (at a1 = 2 it clears
#                   the face by 1 mm); a larger a1 brakes the landing earlier, so less of it reaches inside
#                   Gamma' (Fig 10's LAC peak: 0.31 at a1 = 2, 0.23 at 2.5, 0.16 at 3).
#   clamp a0 = 1    the PPC's a0 (the clamp is a0 (V2n_c - V2n) Q_n; see pfnav/control/harmonic_clamp.py).
#   LAC gain 1.5    alpha_2 of eq 9, with the `inner` profile of the Example-2 text ("an LAC ... between
#                   Gamma and Gamma' with a strength that is set to zero at Gamma'"). The smallest gain that
#                   goes round is between 0.6 and 0.8 (below it the gripper stalls on the top face, x ~
#                   0.8-1.1); 1.5 is about twice that. Gains 1.5-2.5 all give the five behaviours.
#   damping 2       b of u_d = -b V2n (q'^T Q_n) Q_n (N s/m): about the PD's kd = 3, across the band
#                   (0.5-4 also go round; larger b, smoother path: b >= 1 keeps Fig 9's path more than
#                   25 % shakier than Fig 8's, b = 0.5 only 13 %).
#
# How the values were found (they are not a hidden tuning). Fig 10 needs the gripper to get inside Gamma'
# (0.150 m from the top face for this band) during the landing and to rest outside it: the rest point has
# a0 V2n = push < a0/2 on the top face, so "rests outside" holds whenever the PD's push at rest is below
# a0/2 (0.34 N here); "gets inside" is a question of the landing's speed against the PPC's braking. The
# earlier set (target (1.5, 0.3), a1 = 2) landed slowly: closest approach 0.174 m, no LAC. Sweeps with the
# sweep engine (each point: the five Example-2 configs; ranges explored):
#   a0 0.5-1.2, a1 0-3, LAC gain 1-2, target (1.5, 0.3): Fig 10 OK only for a0 <= 0.7 (e.g. a0 = 0.6,
#     a1 = 1.5 gives LAC peak 0.2-0.27, all other figures OK), but a0 < 1 lets targets of the target
#     sweep through the rectangle (above): rejected, a0 stays 1.
#   width 0.2-0.3 x a0 0.7-1 x a1 0.5-2 (LAC gain 2, same target): at a0 = 1 no a1 satisfies both Fig 9
#     (needs a1 >= 2 at width 0.2) and Fig 10 (LAC peak > 0.1 needs a1 <= 1 at width 0.2).
#   target x 1-2.5, y -0.6-0.3, a1 1-2 (a0 = 1, gain 1.5): targets farther below the obstacle land faster
#     and Fig 10 works; then target y -0.5 to -0.1 (x = 1.5, under xi_r) x a1 1.75-3 x LAC gain 1.5-2.5
#     (60 points; per point: no collision in Figs 7-10, Fig 8 reached, Fig 9's jitter > 1.25 x Fig 8's,
#     Fig 10's LAC peak > 0.1, rest beyond Gamma', goal error >= 0.5): a1 = 2.5 works for every y in
#     [-0.5, -0.2] and every gain, a1 = 3 for y in [-0.5, -0.3], a1 = 2 for y in [-0.3, -0.1]; failures
#     are Fig 9 penetrating (small a1, target far below: a1 <= 1.75 at y <= -0.3 with gain 1.5, a1 = 2 at
#     y = -0.5 with gain <= 2) or Fig 10's landing staying outside Gamma' (large a1, target near: a1 >= 2.5 at
#     y = -0.1). Chosen: the middle of that region, y = -0.3, a1 = 2.5, gain 1.5 and a0 = 1 unchanged
#     (Fig 10: closest approach 0.135 m, LAC peak 0.23, rest 0.198 m from the face). Checked with these
#     values: dt = 0.01 gives the same metrics to 3 digits.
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
      a1: 2.5
    - {type: harmonic_lac, name: lac, band: *band, gain: 1.5, profile: inner}
    - {type: harmonic_clamp, name: clamp, band: *band, a0: 1.0}
    - {type: normal_damping, name: damping, band: *band, gain: 2.0}
figures:
  - type: workspace_path
    id: fig8
    caption: "Figure-8 PPC+LAC+Clamp+Damping controls"
    highlight_term: lac  # the samples where the LAC acts (u_lac != 0), from the time series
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
