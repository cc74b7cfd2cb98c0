# Fig 7: an NLAD robot approaches the Fig-2 obstacle from the unperturbed start; the heading phi(t) and
# the attractors of the heading dynamics at every logged time, shaded by |f'|. Same terms as fig2_nlad.yaml.
extends: _fig2_scene.yaml
description: NLAD heading + velocity dynamics in the Fig-2 scene; attractors over time from the logged state.
controller:
  terms:
    # Eqs 18-23 without f_stoch. Values as Fig 5 (pfnav/heading/PARAMETERS.md): lambda_t = 1 /s,
    # beta2 = 0.2 m, R = 0.2 m, beta1 = e^3.25 = 25.79 /s (pitchfork at 0.65 m); default sensor ring:
    # 10 sensors 36 deg apart, 54 deg cones, virtual obstacles on the sensor axes (eq 18).
    - type: nlad_heading
      name: heading
      lambda_t: 1.0
      beta1: 25.790339917193062
      beta2: 0.2
      periodic: images
      sensors: {robot_radius: 0.2, count: 10, dtheta_deg: 54.0, virtual_direction: axis}
    # f_stoch: Q = 1e-3 rad^2/s (heading std sqrt(Q/2a) ~ 1.8 deg in an attractor of slope a = 0.5 /s):
    # large enough to leave the repeller at phi = 0 within a few 1/|f'| after the pitchfork, small
    # enough not to blur the attractor tracking. Held for 0.05 s (5 RK4 steps).
    - {type: heading_noise, name: noise, strength: 1.0e-3, hold: 0.05}
    # Eq 24, V and c's not given (see pfnav/control/nlad_heading.py): V = min(psi_dot_max * distance, v_max)
    # for the target and the closest reading; eq 25 with "<<" as a factor 10: c1 = 10 >= 10 lambda_t,
    # c2 = 260 >= 10 beta1 = 258. psi_dot_max = 0.5 rad/s keeps the fixed points slower than the heading's
    # relaxation (|f'| ~ 0.5-1 /s in the attractors of Fig 5); v_max = 0.1 m/s a modest robot.
    - type: nlad_velocity
      name: velocity
      c1: 10.0
      c2: 260.0
      psi_dot_max: 0.5
      v_max: 0.1
      beta2: 0.2
      sensors: {robot_radius: 0.2, count: 10, dtheta_deg: 54.0, virtual_direction: axis}
analysis:
  type: heading_attractors
  term: heading
  velocity_term: velocity
  n_grid: 1024               # headings per logged sample before brentq refinement
  # "at all times" = the whole run (settle_time 0), in each of 8 noise realisations (batch rows r = 0..7,
  # force from default_rng([seed, r]); realisation 0 is the one drawn). "In, or very near, an attractor"
  # read as within 10 deg: 5 x the noise's own spread (1.8 deg) and well inside the 40-180 deg between an
  # attractor and the nearest repeller in Fig 5's regimes.
  realisations: 8
  settle_time: 0.0
  angle_deg: 10.0
figures:
  - type: heading_attractors
    id: fig7
    caption: "Fig. 7. Temporal evolution of heading direction (black line) and attractors (green diamonds) using NLAD. The color of the diamonds give us information of the strength of the attractors: the darker they are, more stable are."
expect:
  - {kind: check, figure: fig7, metric: tracking.samples_without_attractor, op: eq, value: 0,
     claim: "The heading dynamics has an attractor at every logged time",
     note: "A continuous 2 pi-periodic f that is not identically zero and has a zero always has an attractor; shown as a sanity check of the finder on the logged states."}
  - {kind: paper, figure: fig7, metric: realisations_reached, op: eq, value: 8,
     quote: "The obvious advantage of this method is the asymptotical stability of the entire control scheme, making the system concomitantly robust against perturbations.",
     claim: "The Fig-7 robot reaches the target in all 8 noise realisations"}
  - {kind: paper, figure: fig7, metric: tracking.first_two_attractors_time, op: le, value: 20.0,
     quote: "This bifurcation of the dynamical system is exploited to switch to more appropriate behaviours if necessary.",
     claim: "On the approach the heading dynamics bifurcates (two attractors: turn left or right) in every realisation, before t = 20 s",
     note: "Measured at t = 8.9-9.1 s (8 realisations), 1.5 m from the start at <= 0.1 m/s."}
  - {kind: finding, figure: fig7, metric: tracking.min_max_offset_deg_whole_run, op: ge, value: 30.0,
     quote: "As we can see the heading direction is in, or very close to, an attractor at all times.",
     claim: "Fig 7 over the whole run: in every realisation the heading leaves the attractors by more than 30 deg",
     note: "Measured (8 realisations, 10 deg tolerance): the heading is farther than 10 deg from every attractor for 2.6-4.1 s (longest excursion), worst offsets 51-87 deg at t = 10.1-11.7 s. The excursion starts at t = 8.2-8.6 s, as the attractor at psi_t flattens before the pitchfork (crossed at t = 8.9-9.1 s, when two attractors appear), and lasts while the heading sits on the new repeller until the stochastic force pushes it out (t = 11.0-12.7 s): the attractors move away as sqrt(d* - d) faster than the heading follows. A few 0.1-0.2 s excursions follow at t = 27-29 s when side sensors switch on or off and the attractors jump. Outside these the heading stays within 10 deg (90 % of the logged samples in the worst realisation)."}
  - {kind: finding, figure: fig7, metric: tracking.min_longest_excursion, op: ge, value: 1.0,
     quote: "By design we make the system to be at all times in, or very near, an attractor so that the overt behaviour is really generated by attractor solutions of the dynamical system.",
     claim: "Fig 7: in every realisation the heading stays more than 10 deg from any attractor for over 1 s at a stretch",
     note: "Measured longest excursions 2.6-4.1 s (8 realisations), right after the pitchfork; see the claim above."}
