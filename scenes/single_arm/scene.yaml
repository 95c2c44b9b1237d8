# One UR5 with a simple hand on a pedestal, at a table with a box on it: small and fast,
# for tests and first steps. World: x forward, y left, z up; the arm's base frame is the
# UR5 controller's base frame (DH frame 0) on top of the pedestal.
scene: single_arm
description: One UR5 with a hand at a table, a box to reach around
motion_resolution: 0.02

robots:
  - name: arm
    urdf: ../robots/ur5_hand.urdf
    base: {position: [0.0, 0.0, 0.5]}

obstacles:
  - {name: pedestal, shape: box, size: [0.2, 0.2, 0.5], pose: {position: [0.0, 0.0, 0.25]}, color: [0.5, 0.5, 0.55, 1]}
  - {name: table, shape: box, size: [0.6, 1.0, 0.04], pose: {position: [0.6, 0.0, 0.38]}, color: [0.76, 0.6, 0.42, 1]}
  - {name: box, shape: box, size: [0.12, 0.12, 0.30], pose: {position: [0.55, 0.0, 0.55]}, color: [0.8, 0.3, 0.2, 1]}

configurations:
  home: {arm: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]}
  # hand pointing down beside the box, left and right of it (sinergia-cli ik, tcp at y = +-0.3)
  start: {arm: [0.6745, -2.0452, -1.6763, -0.9909, 1.5708, -0.8963]}
  goal: {arm: [-0.3242, -2.0452, -1.6763, -0.9909, 1.5708, -1.8950]}
