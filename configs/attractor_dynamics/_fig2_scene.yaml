# attractor_dynamics, the Fig-2 scenario as a time simulation (base file, not run on its own):
# "The robot is facing an obstacle and behind this obstacle there is a target to be reached."
# The paper gives no geometry; the numbers below are the ones of the Fig 3-5 analyses
# (pfnav/heading/PARAMETERS.md) for the disc: r = 0.1 m straight ahead; the target at (1.5, 0) is 1.4 m
# behind its surface on the same line (the Fig 3-4 snapshots put it 0.5 m behind, khatib_critical_points
# 0.6 m: three geometries, PARAMETERS.md section E). The robot is a disc of radius R = 0.2 m (eq 20's
# R): it collides when its centre comes within R of the obstacle's surface (min_clearance, centre to
# surface, < 0.2 m); the clearance claims ask for R + 5 cm.
paper: attractor_dynamics
plant:
  type: heading_robot        # states x, y, phi, v; controls phi' and v' (eqs 16-17)
obstacles:
  - name: pole
    shape: {type: circle, center: [0.0, 0.0], radius: 0.1}
controller:
  goal: [1.5, 0.0]
  goal_tolerance: 0.05       # m; "reached" = robot centre within 5 cm of the target
# Robot centre 1.8 m before the obstacle centre: rim-to-surface distance 1.5 m = the far end of Fig 5's
# distance axis, heading straight at the obstacle (phi = 0 = psi_t), at rest.
initial: {x: -1.8, y: 0.0, phi: 0.0, v: 0.0}
sim:
  t_final: 60.0              # the NLAD robot arrives at ~40 s (measured); PFM runs settle earlier
  dt: 0.01                   # RK4 step; stiffest rate c2 w = 260 exp(-d/0.2) (eq 24) is ~ 13 /s at the
                             # closest measured rim distance (~0.3 m): dt * rate << 2.78 (RK4 stability)
  record_dt: 0.1             # logged samples; Fig 7's attractors are found at each (10 per second)
  seed: 7                    # seed of the stochastic force; any seed, stated for reproducibility
  stop_at_goal: true
  goal_speed_tolerance: 0.05 # m/s
