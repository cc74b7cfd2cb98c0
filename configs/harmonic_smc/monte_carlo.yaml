# Robustness over everything the paper leaves open (issues 11, 20), in scenes that THREATEN the robot: both
# obstacles are drawn on a collision course with the obstacle-blind robot (monte_carlo_blind.yaml runs the
# same scenes with a field that ignores the obstacles: every rate here has its blind rate beside it there and
# in configs/harmonic_smc/README.md). The paper's sentence: "The performances in simulation are
# satisfactory, putting into evidence the robustness of the control system with respect to external
# disturbances and parameter variations, as well as the ability of the reference trajectory to adapt to
# time-varying environments."
#
# The blind robot (the scene's start, straight to the goal) crosses the goal's 6 m circle at t = 8.65 s at
# bearing 170.37 deg, and the point 8.5 m from the goal, (-8.38, 1.42), at 6.15 s (threat_no_field's run).
# Drawn per scene (uniform):
# - obstacle 1 (a disc of radius 0.25-0.5 m on the paper's 6 m orbit about the goal): angular speed in
#   [-0.15, 0.15] rad/s (both ways, up to 0.9 m/s); it is within 0.12 rad (0.72 m) of the blind robot's
#   crossing point at a time (`epoch`) within 1 s of the blind robot's crossing: a centre 0.72 + 0.9 m =
#   1.6 m at most from the blind robot then, inside R + 1 m = 2 m;
# - obstacle 2 (a rectangle of sides 0.4-0.8 x 0.3-0.6 m, any orientation: circumscribed radius <= 0.5 m):
#   speed in [0.5, 1.0] m/s (the paper's 0.75 and up to the robot's v0), heading in [15.5, 145.5] deg
#   (crossing the blind path from below, from the side of the paper's start (-14, -4)); its centre is in the
#   1 m square about (-8.38, 1.42) at a time within 1 s of 6.15 s: at most 0.71 + 1.0 m = 1.7 m from the
#   blind robot then. Every such line passes >= 3 m from the goal (the safe zone of eq 27 plus the
#   obstacle: section V's assumption; tests/papers/test_harmonic_smc_monte_carlo.py checks every drawn
#   scene), so the heading-on and following directions, whose lines cross the safe zone, are not drawn
#   (the hard scene, hard_scene.yaml, has an obstacle as fast as the robot);
# - the plant: m, J in [9, 11] (the bounds (4)); N_t, N_r frequencies in [0.2, 5] rad/s and phases in
#   [0, 2 pi) (amplitudes 0.5 as in the paper).
# Each obstacle's shape and motion parameters are batch fields, so the scenes run as batched chunks (no
# analysis: the plain simulation's metrics). Claims on the sliding variables need the per-sample reference
# (the analysis, point by point): they are the scenario's and hard_scene's.
# Integration: dt = 20 ms (the scenario at 20 ms against its 10 ms run: tests/papers/test_harmonic_smc.py);
# each point stops once the controller has brought the robot to rest (|vC| < 1 cm/s) within 2 cm of the
# goal, so `final_time` is its arrival (t_final = 60 s for one that never arrives).
# Percentiles are claimed as rates on a threshold: the p-th percentile of X <= a  <=>  X <= a in >= p % of
# the scenes. The thresholds and rates are the paper's (40 s: its plotted time; no contact) and were set
# before the scenes were run.
extends: _scene.yaml
name: harmonic_smc/monte_carlo
description: "1000 threatening random scenes over every free choice of the paper: reached / collided / clearance / arrival rates."
obstacles:
  - name: obstacle1
    shape: {type: grown, by: 0.5, shape: {type: circle, center: [-5.91545149202822, 1.0037099408998116], radius: 0.5}}
    motion: {type: circular, pivot: [0.0, 0.0], angular_speed: 0.1, reference: [-5.91545149202822, 1.0037099408998116],
             epoch: 8.65}
  - name: obstacle2
    shape: {type: grown, by: 0.5, shape: {type: rectangle, center: [-8.380222947039979, 1.4219224162747333],
                                          size: [0.8, 0.6], angle: 0.0}}
    motion: {type: linear, speed: 0.75, heading: 1.0471975511965976, epoch: 6.15}
sim:
  t_final: 60.0
  dt: 0.02
  record_dt: 0.05
  stop_at_goal: true
  goal_speed_tolerance: 0.01
  # Two chunks of 500 scenes (one per core): the field's numpy calls cost about as much at 128 rows as at
  # 500, so large chunks are the fast ones (1000 scenes: ~1 min CPU).
  batch_size: 500
sweep:
  random:
    n: 1000
    seed: 2007
    parameters:
      obstacles[0].motion.angular_speed: {low: -0.15, high: 0.15}
      obstacles[0].motion.phase: {low: -0.12, high: 0.12}
      obstacles[0].motion.epoch: {low: 7.65, high: 9.65}
      obstacles[0].shape.shape.radius: {low: 0.25, high: 0.5}
      obstacles[1].motion.speed: {low: 0.5, high: 1.0}
      obstacles[1].motion.heading: {low: 0.27052603405912107, high: 2.5394590270097507}
      obstacles[1].motion.epoch: {low: 5.15, high: 7.15}
      obstacles[1].shape.shape.center[0]: {low: -8.880222947039979, high: -7.880222947039979}
      obstacles[1].shape.shape.center[1]: {low: 0.9219224162747333, high: 1.9219224162747333}
      obstacles[1].shape.shape.size[0]: {low: 0.4, high: 0.8}
      obstacles[1].shape.shape.size[1]: {low: 0.3, high: 0.6}
      obstacles[1].shape.shape.angle: {low: 0.0, high: 3.141592653589793}
      plant.mass: {low: 9.0, high: 11.0}
      plant.inertia: {low: 9.0, high: 11.0}
      plant.Nt_frequency: {low: 0.2, high: 5.0}
      plant.Nt_phase: {low: 0.0, high: 6.283185307179586}
      plant.Nr_frequency: {low: 0.2, high: 5.0}
      plant.Nr_phase: {low: 0.0, high: 6.283185307179586}
  save_timeseries: {first: 8}
expect:
  - {kind: paper, metric: reached, op: eq, value: true, over: rate, min_rate: 0.95,
     quote: "The considered sliding mode controller can make the robot follow the prescribed trajectory, avoiding moving obstacles in its workspace, and reaching the goal point.",
     claim: "over threatening scenes, the robot reaches the goal in >= 95 % of them"}
  - {kind: paper, metric: collided, op: eq, value: true, over: rate, max_rate: 0.05,
     quote: "The considered sliding mode controller can make the robot follow the prescribed trajectory, avoiding moving obstacles in its workspace, and reaching the goal point.",
     note: "The same scenes without avoidance (monte_carlo_blind.yaml): the blind robot's disc touches an obstacle in most of them.",
     claim: "over threatening scenes, the robot's disc touches an obstacle in <= 5 % of them"}
  # Clearance as a distribution: the 5th percentile of the closest gap between the robot's disc and an
  # obstacle is >= 0 (the same statement as above, as a percentile), and the 1st percentile: no scene but
  # 1 in 100 comes within 0.25 m of penetration (a quarter of R, the obstacle radius plus the robot's).
  - {kind: paper, metric: min_clearance, op: ge, value: 0.0, over: rate, min_rate: 0.95,
     quote: "As it is apparent, the robot correctly avoids the obstacles and reaches the goal point.",
     claim: "5th percentile of the closest disc-obstacle gap >= 0 m over threatening scenes"}
  - {kind: paper, metric: min_clearance, op: ge, value: -0.25, over: rate, min_rate: 0.99,
     quote: "As it is apparent, the robot correctly avoids the obstacles and reaches the goal point.",
     claim: "1st percentile of the closest disc-obstacle gap >= -0.25 m (no penetration deeper than R/4 in 99 % of the scenes)"}
  - {kind: paper, metric: final_time, op: le, value: 40.0, over: rate, min_rate: 0.5,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     claim: "median arrival time (the controller has stopped the robot within 2 cm of the goal) <= 40 s, the paper's plotted time"}
  - {kind: paper, metric: final_time, op: le, value: 40.0, over: rate, min_rate: 0.9,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     claim: "90th percentile of the arrival time <= 40 s"}
