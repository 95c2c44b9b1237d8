# The right arm of the dual-arm system with a 16-joint Allegro hand, before the table with the
# grasp objects: seed 000, "Including hand movements" (SEED_SPECS S4.2, S4.6, S4.8).
#
# World frame as in dual_arm/: origin at the torso origin, x to the robot's right, y forward
# (towards the table), z up; the right UR5 on the same mount. The left arm is not modelled
# [C]: the grasps are one-handed and the planned system is the right arm-hand, 6 + 16 = 22 DOF.
#
# Joint order of `right` (the URDF loader's, depth-first with children by joint name): the six
# arm joints, then joint_0.0-3.0 (index), joint_12.0-15.0 (thumb), joint_4.0-7.0 (middle),
# joint_8.0-11.0 (ring). Code that needs the Allegro order (0 ... 15) goes by name.
scene: hand_arm
description: The right UR5 with an Allegro hand at a table with the grasp objects and a can between two boxes
motion_resolution: 0.01   # rad: SEED_SPECS S4.7's delta; the fingers are short, 0.02 rad lets them skip

robots:
  - name: right
    urdf: ../robots/ur5_allegro_right.urdf
    base: {position: [0.2396, 0.0, 0.6099], rpy: [0.0, 2.356194490192345, 0.0]}

obstacles:
  - {name: torso, shape: box, size: [0.30, 0.24, 0.90], pose: {position: [0.0, -0.03, 0.12]}, color: [0.55, 0.57, 0.6, 1]}
  - {name: head, shape: sphere, radius: 0.10, pose: {position: [0.0, 0.0, 0.80]}, color: [0.55, 0.57, 0.6, 1]}
  - {name: table, shape: box, size: [1.20, 0.70, 0.04], pose: {position: [0.0, 0.65, 0.10]}, color: [0.76, 0.6, 0.42, 1]}
  # the study's can stands between two boxes (SEED_SPECS S4.8) [C: sizes and gaps]. The hand
  # comes in between the can and box_right (palm to the can, its back and wrist to the box): the
  # box 10.7 cm from the can is the closest at which every family's grasp has room (at 8.7 cm the
  # precision and lateral-pinch palms, 3-3.5 cm further out, put the wrist into the box and no
  # IK solution is free)
  - {name: box_left, shape: box, size: [0.06, 0.16, 0.16], pose: {position: [0.07, 0.52, 0.20]}, color: [0.5, 0.45, 0.7, 1]}
  - {name: box_right, shape: box, size: [0.06, 0.16, 0.16], pose: {position: [0.39, 0.52, 0.20]}, color: [0.5, 0.45, 0.7, 1]}

# On the table top (z = 0.12). The can is the study's target (6.6 cm, as in dual_arm/); the nine
# objects of the grasp demonstrations (SEED_SPECS S4.6 [C]) stand at the left, out of the way.
objects:
  - {name: soda_can, shape: cylinder, radius: 0.033, length: 0.122, pose: {position: [0.22, 0.52, 0.181]}, color: [0.85, 0.85, 0.9, 1]}
  - {name: cylinder_80, shape: cylinder, radius: 0.04, length: 0.15, pose: {position: [-0.50, 0.80, 0.195]}, color: [0.8, 0.2, 0.2, 1]}
  - {name: cylinder_50, shape: cylinder, radius: 0.025, length: 0.15, pose: {position: [-0.38, 0.80, 0.195]}, color: [0.8, 0.4, 0.2, 1]}
  - {name: cylinder_20, shape: cylinder, radius: 0.01, length: 0.12, pose: {position: [-0.28, 0.80, 0.18]}, color: [0.8, 0.6, 0.2, 1]}
  - {name: sphere_80, shape: sphere, radius: 0.04, pose: {position: [-0.50, 0.66, 0.16]}, color: [0.2, 0.6, 0.8, 1]}
  - {name: sphere_40, shape: sphere, radius: 0.02, pose: {position: [-0.40, 0.66, 0.14]}, color: [0.2, 0.4, 0.8, 1]}
  - {name: disk_100, shape: cylinder, radius: 0.05, length: 0.02, pose: {position: [-0.28, 0.64, 0.13]}, color: [0.3, 0.7, 0.3, 1]}
  - {name: cube_30, shape: box, size: [0.03, 0.03, 0.03], pose: {position: [-0.50, 0.52, 0.135]}, color: [0.2, 0.6, 0.3, 1]}
  - {name: plate, shape: box, size: [0.12, 0.08, 0.004], pose: {position: [-0.36, 0.50, 0.122]}, color: [0.7, 0.7, 0.7, 1]}
  - {name: key, shape: box, size: [0.06, 0.02, 0.003], pose: {position: [-0.22, 0.48, 0.1215]}, color: [0.9, 0.8, 0.2, 1]}

# The thumb's proximal capsule covers its joint, which the palm box covers too: the pair touches
# in a quarter of all thumb postures without the real hand's links touching [C].
allowed_collisions:
  - [right/palm, right/link_14.0]

# The arm as in dual_arm/'s home; the hand relaxed (fingers slightly flexed, thumb opposed).
configurations:
  home: {right: [-2.4386, -1.4508, 2.5076, -1.3195, 0.9351, 2.5374,
                 0.0, 0.2, 0.2, 0.2,   0.6, 0.2, 0.2, 0.2,   0.0, 0.2, 0.2, 0.2,   0.0, 0.2, 0.2, 0.2]}
