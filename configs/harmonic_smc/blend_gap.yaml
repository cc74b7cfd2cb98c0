# Section VI's blend where it matters (not in the paper's figures): two obstacles placed symmetrically about
# the robot's straight line to the goal, so that the robot's path runs where their distances d are "very
# close to each other" for a time interval -- the situation in which the paper says switching to the nearest
# obstacle's field "could make the trajectory of the robot present a chattering-like behavior". The paper's
# scene (scenario.yaml) never brings d1 and d2 close for long, so it cannot tell the blend from hard switching.
#
# Everything as in _scene.yaml (robot, start, goal, gains, R, h, Rbar, Delta_d-bar = 1 m, dt = 10 ms), except
# the obstacles: two static discs of the base's obstacle-1 size (radius 0.5 m, grown by the 0.5 m footprint),
# centred at the midpoint (-6, 1) of the straight line start-goal, +-2 m along its normal. Why 2 m: section
# VII assumes the centres are at least 2R apart (the minimum security circles do not overlap); 4 m = 4R apart,
# twice the minimum, leaves the robot that keeps to the line 1 m (= R) of clearance to each disc -- a gap it
# can pass, not a squeeze. Static: the simplest pair with d1 = d2 along the whole line, from the start on
# (moving obstacles give d1 = d2 for long only if they move in parallel: the pair moving head-on at 0.3 m/s,
# checked: the same outcome on both claims below, values in their comments).
# The blend (Delta_d-bar = 1 m) averages the two symmetric fields on the line; hard switching (ablation
# `no_blend`: `--set 'controller.terms[0].ablate=[no_blend]'`) takes the nearer one's, which pushes the robot
# toward the other obstacle. dt = 10 ms as in _scene.yaml; checked at 5 ms (`--set sim.dt=0.005`): the same
# claims pass and fail (the measured values at both steps are in the comments of the claims).
extends: _scene.yaml
name: harmonic_smc/blend_gap
description: "Two static obstacles symmetric about the robot's straight line to the goal: d1 = d2 along the path (section VI's blend)."
analysis:   # scenario.yaml's (reference.csv: d_j, the nearest obstacle, s_r)
  type: smc_reference
  term: smc
  settle_time: 1.0
  eps_t: 0.05
  eps_r: 0.05
  final_window: 5.0
  final_exclude: 0.0
obstacles:
  - name: obstacle1
    # (-6, 1) + 2 m along the normal (0.164, 0.986) of the line start-goal: left of the robot's line
    shape: {type: grown, by: 0.5, shape: {type: circle, center: [-5.671202025389285, 2.9727878476642875], radius: 0.5}}
    motion: {type: static}
  - name: obstacle2
    # (-6, 1) - 2 m along the normal: right of it
    shape: {type: grown, by: 0.5, shape: {type: circle, center: [-6.328797974610715, -0.9727878476642875], radius: 0.5}}
    motion: {type: static}
figures:
  - type: smc_trajectory
    id: blend_gap
    caption: "Not in the paper: two static obstacles symmetric about the robot's straight line to the goal (d1 = d2 on it), with section VI's blend."
    extent: [-13.0, 1.0, -5.0, 6.0]
  - type: table_panels
    id: blend_gap_distances
    caption: "Not in the paper: the distances d_j = delta1(j) - R~(j) of section VI and the nearest obstacle."
    panels:
      - title: Distance to each security circle
        ylabel: "$d_j = \\delta_1(j) - \\tilde R_j$ [m]"
        curves:
          - {column: d_obstacle1, label: "$d_1$"}
          - {column: d_obstacle2, label: "$d_2$"}
      - title: Nearest obstacle (index)
        ylabel: nearest
        curves: [{column: nearest, label: "nearest (0: obstacle 1, 1: obstacle 2)", width: 0.8}]
      - title: Sliding manifold s_r
        ylabel: "$s_r$ [rad/s] (symlog)"
        yscale: symlog
        linthresh: 0.05
        curves: [{column: s_r, label: "$s_r$", width: 0.8}]
expect:
  - {kind: paper, metric: collided, op: eq, value: false, figure: blend_gap,
     quote: "As it is apparent, the robot correctly avoids the obstacles and reaches the goal point.",
     claim: "gap scene: the robot's disc never touches either obstacle"}
  - {kind: paper, metric: arrival.arrival_time, op: le, value: 40.0, figure: blend_gap,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     claim: "gap scene: it reaches the goal (within 2 cm, for good) within 40 s (Fig 6's time axis)"}
  # The path: the same claim and threshold as scenario.yaml (total turning <= one full turn, 2 pi rad).
  # Measured (dt 10 ms / 5 ms): the blend 0.18 / 0.17 rad (the 0.165 rad turn from phi = 0 onto the line to
  # the goal, and a straight path through the gap); hard switching (no_blend) 2.30 / 2.31 rad: a weave
  # about the line, the nearest obstacle flipping every ~0.6 s from t = 0 to 9 s (13 flips in the 50 ms
  # log), 11 reversals of the turning direction, the heading swinging -0.33..+0.16 rad about the line's
  # -0.165 rad, up to 0.28 m off the line. A zig-zag, but less than one full turn in all: this claim does
  # NOT kill no_blend (nor at centre offsets 1.5 / 3 m: 3.24 / 1.97 rad, nor with the pair moving
  # head-on at 0.3 m/s: 1.94 rad). The threshold is kept at one turn, not lowered to the measured values.
  - {kind: paper, metric: heading_variation, op: le, value: 6.283185307179586, figure: blend_gap,
     quote: "if in a time interval the values of d for different obstacles are very close to each other, the switchings could be too frequent, and this could make the trajectory of the robot present a chattering-like behavior.",
     note: "d1 = d2 along the robot's whole line to the goal: the situation the paper describes. With the blend the path has no chattering: its total turning is below one full turn (2 pi rad).",
     claim: "gap scene: no chattering-like path where d1 = d2: the robot's total turning over the run <= 2 pi rad"}
  # The heading loop: scenario.yaml's Fig 8 claim and band (eps_r = 0.05 rad/s, ten times the sign law's
  # chattering at 5 ms). Each switch of the nearest obstacle makes phi_d jump and kicks s_r (the mechanism
  # of the paper's "switchings could be too frequent"). Measured (10 ms / 5 ms): the blend 0.0019 / 0.0009
  # rad/s; no_blend 0.30 / 0.33 rad/s, |s_r| up to 1.95 rad/s, in the band only 43 % of the law phase:
  # this claim kills no_blend (centre offsets 1.5 / 3 m: 0.85 / 0.09; moving pair: 0.17 rad/s).
  - {kind: paper, metric: sliding.s_r_median_abs, op: le, value: 0.05, figure: blend_gap_distances,
     quote: "Fig. 8 represents the sliding manifolds relative to the translational and the rotational component, respectively, which are both efficiently steered to zero by the controller.",
     note: "Where d1 = d2 the blend keeps phi_d continuous; hard switching makes it jump at every change of the nearest obstacle, and s_r leaves its band after each.",
     claim: "gap scene: s_r is steered to zero where d1 = d2: the median |s_r| after 1 s (before the terminal mode) <= 0.05 rad/s"}
