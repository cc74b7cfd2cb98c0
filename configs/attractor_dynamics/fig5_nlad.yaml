# Fig 5: bifurcation diagram of the NLAD heading dynamics (eq 23 without f_stoch) vs obstacle distance.
extends: _bifurcation.yaml
description: Fixed points of the NLAD heading dynamics vs distance to the obstacle (Fig-2 snapshot).
analysis:
  heading: {law: nlad}
figures:
  - type: bifurcation_diagram
    id: fig5
    caption: "Fig. 5. Bifurcation diagram for the NLAD approach using Eq. 23."
expect:
  - {metric: bands.beyond_65cm.min_attractors, op: eq, value: 1, figure: fig5,
     claim: "Fig 5, beyond 65 cm: an attractor and a repeller (min number of attractors)"}
  - {metric: bands.beyond_65cm.max_attractors, op: eq, value: 1, figure: fig5,
     claim: "Fig 5, beyond 65 cm: an attractor and a repeller (max number of attractors)"}
  - {metric: bands.beyond_65cm.min_repellers, op: eq, value: 1, figure: fig5,
     claim: "Fig 5, beyond 65 cm: an attractor and a repeller (min number of repellers)"}
  - {metric: bands.beyond_65cm.max_repellers, op: eq, value: 1, figure: fig5,
     claim: "Fig 5, beyond 65 cm: an attractor and a repeller (max number of repellers)"}
  - {metric: bands.from_65_to_20cm.min_attractors, op: eq, value: 2, figure: fig5,
     claim: "Fig 5, from 65 cm to 20 cm: two attractors and two repellers (min number of attractors)"}
  - {metric: bands.from_65_to_20cm.max_attractors, op: eq, value: 2, figure: fig5,
     claim: "Fig 5, from 65 cm to 20 cm: two attractors and two repellers (max number of attractors)"}
  - {metric: bands.from_65_to_20cm.min_repellers, op: eq, value: 2, figure: fig5,
     claim: "Fig 5, from 65 cm to 20 cm: two attractors and two repellers (min number of repellers)"}
  - {metric: bands.from_65_to_20cm.max_repellers, op: eq, value: 2, figure: fig5,
     claim: "Fig 5, from 65 cm to 20 cm: two attractors and two repellers (max number of repellers)"}
  - {metric: bands.from_20_to_10cm.min_attractors, op: eq, value: 1, figure: fig5,
     claim: "Fig 5, from 20 cm to 10 cm: one attractor and one repeller (min number of attractors)"}
  - {metric: bands.from_20_to_10cm.max_attractors, op: eq, value: 1, figure: fig5,
     claim: "Fig 5, from 20 cm to 10 cm: one attractor and one repeller (max number of attractors)"}
  - {metric: bands.from_20_to_10cm.min_repellers, op: eq, value: 1, figure: fig5,
     claim: "Fig 5, from 20 cm to 10 cm: one attractor and one repeller (min number of repellers)"}
  - {metric: bands.from_20_to_10cm.max_repellers, op: eq, value: 1, figure: fig5,
     claim: "Fig 5, from 20 cm to 10 cm: one attractor and one repeller (max number of repellers)"}
  - {metric: pitchfork.within_resolution, op: eq, value: true, figure: fig5,
     claim: "The pitchfork (attractor at psi_t becomes a repeller) lies at d* = beta2 ln(beta1/lambda_t) within the 1 mm grid"}
  - {metric: pitchfork.measured, op: approx, value: 0.65, abs: 0.001, figure: fig5,
     claim: "A supercritical pitchfork at 65 cm"}
  - {metric: pitchfork.formula, op: approx, value: 0.65, abs: 1.0e-9, figure: fig5,
     claim: "d* = beta2 ln(beta1/lambda_t) = 0.65 m with the derived beta1, beta2, lambda_t"}
