# Robustness over everything the paper leaves open (issue 11): 200 seeded scenes drawn uniformly. The
# paper's sentence: "The performances in simulation are satisfactory, putting into evidence the robustness
# of the control system with respect to external disturbances and parameter variations, as well as the
# ability of the reference trajectory to adapt to time-varying environments." Drawn per scene:
# - obstacle 1 (6 m orbit about the goal): angular speed in [-0.15, 0.15] rad/s (both directions, up to
#   0.9 m/s, below the robot's v0), start phase in [0, 2 pi) from _scene.yaml's start point;
# - obstacle 2 (from (-14, -4) at 0.75 m/s): heading in [28, 364] deg, i.e. every heading but 4-28 deg,
#   those whose line passes within 3 m of the goal (the safe zone of eq 27 plus the obstacle: the paper
#   assumes no obstacle enters the safe zone);
# - sizes: obstacle 1's radius in [0.25, 0.5] m, obstacle 2's sides from the edges x in [-14.4, -14.2] /
#   [-13.8, -13.6], y in [-4.3, -4.15] / [-3.85, -3.7] (0.4-0.8 m by 0.3-0.6 m, centre within 0.1 m of
#   (-14, -4)): every size whose circumscribed radius plus the robot's 0.5 m fits in R = 1 m (section IV);
# - the plant: m, J in [9, 11] (the bounds (4)); N_t, N_r frequencies in [0.2, 5] rad/s and phases in
#   [0, 2 pi) (amplitudes 0.5 as in the paper).
# Integration: dt = 20 ms, to keep 200 unbatched scenes affordable (the engine batches plant parameters but
# not obstacle ones, so every scene is its own batch): the scenario at 20 ms against its 10 ms run is in
# tests/papers/test_harmonic_smc.py (measured: arrival 18.24 vs 18.25 s, clearance 1.598 m both);
# each point stops once the controller has brought the robot to rest (|vC| < 1 cm/s) within 2 cm of the
# goal; the arrival time (arrival.arrival_time, from the analysis: the time from which the robot stays
# within 2 cm of the goal) is the same with the stop rule off (the controller holds the robot there).
# Arrival-time median and 90th percentile: the engine has no percentile aggregation, so they are claimed as
# rates on a threshold: median <= 40 s <=> >= 50 % of the scenes arrive by 40 s; 90th percentile <= 40 s
# <=> >= 90 % do. The thresholds (rates included) were set before the 200 scenes were run.
# Measured (dt 20 ms): reached 200/200, collided 0/200 (closest 0.37 m), arrival median 17.3 s, 90th
# percentile 18.3 s, max 32.2 s; s_t in band 200/200; s_r back after every event 200/200, within the bound
# after every event 181/200 (Wilson 86-94 %: the 90 % threshold lies inside the interval), in band >= 95 %
# between events 188/200. Cost: 200 unbatched scenes, 7.3 min CPU (25 min wall on a loaded machine).
extends: _scene.yaml
name: harmonic_smc/monte_carlo
description: "200 random scenes over every free choice of the paper: reached / collided / arrival / sliding rates."
# Each scene runs the scenario's analysis (the reference and sliding variables at every logged sample), so
# the per-scene metrics include arrival.arrival_time and the sliding-band fractions.
analysis:
  type: smc_reference
  term: smc
  settle_time: 1.0
  eps_t: 0.05
  eps_r: 0.05
  final_window: 5.0
  final_exclude: 0.0
sim:
  t_final: 60.0
  dt: 0.02
  record_dt: 0.05
  stop_at_goal: true
  goal_speed_tolerance: 0.01
sweep:
  random:
    n: 200
    seed: 2007
    parameters:
      obstacles[0].motion.angular_speed: {low: -0.15, high: 0.15}
      obstacles[0].motion.phase: {low: 0.0, high: 6.283185307179586}
      obstacles[1].motion.heading: {low: 0.4886921905584123, high: 6.353015688369566}
      obstacles[0].shape.shape.radius: {low: 0.25, high: 0.5}
      obstacles[1].shape.shape.xmin: {low: -14.4, high: -14.2}
      obstacles[1].shape.shape.xmax: {low: -13.8, high: -13.6}
      obstacles[1].shape.shape.ymin: {low: -4.3, high: -4.15}
      obstacles[1].shape.shape.ymax: {low: -3.85, high: -3.7}
      plant.mass: {low: 9.0, high: 11.0}
      plant.inertia: {low: 9.0, high: 11.0}
      plant.Nt_frequency: {low: 0.2, high: 5.0}
      plant.Nt_phase: {low: 0.0, high: 6.283185307179586}
      plant.Nr_frequency: {low: 0.2, high: 5.0}
      plant.Nr_phase: {low: 0.0, high: 6.283185307179586}
  save_timeseries: false
expect:
  - {kind: paper, metric: reached, op: eq, value: true, over: rate, min_rate: 0.95,
     quote: "The considered sliding mode controller can make the robot follow the prescribed trajectory, avoiding moving obstacles in its workspace, and reaching the goal point.",
     claim: "over the open scene, the robot reaches the goal in >= 95 % of the scenes"}
  - {kind: paper, metric: collided, op: eq, value: true, over: rate, max_rate: 0.05,
     quote: "The considered sliding mode controller can make the robot follow the prescribed trajectory, avoiding moving obstacles in its workspace, and reaching the goal point.",
     claim: "over the open scene, the robot's disc touches an obstacle in <= 5 % of the scenes"}
  - {kind: paper, metric: arrival.arrival_time, op: le, value: 40.0, over: rate, min_rate: 0.5,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     claim: "median arrival time <= 40 s (the paper's plotted time): >= 50 % of the scenes within 2 cm of the goal for good by 40 s"}
  - {kind: paper, metric: arrival.arrival_time, op: le, value: 40.0, over: rate, min_rate: 0.9,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     claim: "90th percentile of the arrival time <= 40 s: >= 90 % of the scenes arrive by 40 s"}
  - {kind: paper, metric: sliding.s_t_fraction_within, op: ge, value: 0.95, over: rate, min_rate: 0.9,
     quote: "Fig. 8 represents the sliding manifolds relative to the translational and the rotational component, respectively, which are both efficiently steered to zero by the controller.",
     claim: "s_t steered to zero (|s_t| <= 0.05 m/s >= 95 % of the time after 1 s) in >= 90 % of the scenes"}
  - {kind: paper, metric: sliding.reaching_unreturned, op: eq, value: 0, over: rate, min_rate: 0.95,
     quote: "The sliding variable sr tends to diverge instantaneously, but, as soon as the considered time instant has passed, the control variable tau_r is again capable of steering sr to zero.",
     claim: "after every switching event s_r comes back to its band, in >= 95 % of the scenes"}
  - {kind: paper, metric: sliding.reaching_late, op: eq, value: 0, over: rate, min_rate: 0.9,
     quote: "The sliding variable sr tends to diverge instantaneously, but, as soon as the considered time instant has passed, the control variable tau_r is again capable of steering sr to zero.",
     claim: "... within the reaching-time bound of eqs 11-13 after every event, in >= 90 % of the scenes"}
  - {kind: paper, metric: sliding.between_events_fraction_within, op: ge, value: 0.95, over: rate, min_rate: 0.9,
     quote: "Fig. 8 represents the sliding manifolds relative to the translational and the rotational component, respectively, which are both efficiently steered to zero by the controller.",
     claim: "between switching events |s_r| <= 0.05 rad/s >= 95 % of the time, in >= 90 % of the scenes"}
