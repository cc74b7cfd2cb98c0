# Fig 6: the path of the gripper in free space (u_l = 0): joint PD only, no steering control.
extends: _ex2_base.yaml
description: Polar arm, joint PD only; the free path to the target crosses the rectangle.
figures:
  - type: workspace_path
    id: fig6
    caption: "Figure-6 Robot path in the free space."
expect:
  - kind: paper
    metric: min_clearance
    op: lt
    value: 0.0
    quote: "In Figure-7 a rectangular obstacle occupying the region (0.6 <= x <= 6, 0.8 <= y <= 1.2) is placed in the path of the arm."
    claim: "Fig 6: the free path crosses the rectangle (the target is behind it)"
    figure: fig6
  - kind: paper
    metric: reached
    op: eq
    value: true
    quote: "u_g properly controls the robot in the obstacle-free space, and drives the motion to the desired target."
    claim: "Fig 6: in free space the PD drives the gripper to the target"
    figure: fig6
