# dual_arm/ with a 16-joint Allegro hand on each arm (scripts/generate_ur5_allegro_urdf.py):
# the same mount, table, objects and arm postures; each hand relaxed (fingers slightly flexed,
# thumb opposed). Per robot: the six arm joints, then joint_0.0-3.0, joint_12.0-15.0,
# joint_4.0-7.0, joint_8.0-11.0 (the URDF loader's order). No tasks: the tasks are dual_arm/'s.
scene: dual_arm_hands
description: Two UR5 arms with Allegro hands on a torso, at a table with the seed-001 task objects
motion_resolution: 0.02   # rad: largest joint change between two checked states of a motion

robots:
  - name: left
    urdf: ../robots/ur5_allegro_left.urdf
    base: {position: [-0.2396, 0.0, 0.6099], rpy: [0.0, -2.356194490192345, 0.0]}
  - name: right
    urdf: ../robots/ur5_allegro_right.urdf
    base: {position: [0.2396, 0.0, 0.6099], rpy: [0.0, 2.356194490192345, 0.0]}

obstacles:
  - {name: torso, shape: box, size: [0.30, 0.24, 0.90], pose: {position: [0.0, -0.03, 0.12]}, color: [0.55, 0.57, 0.6, 1]}
  - {name: head, shape: sphere, radius: 0.10, pose: {position: [0.0, 0.0, 0.80]}, color: [0.55, 0.57, 0.6, 1]}
# The table top is 0.49 m below the shoulders: for the UR5's 0.425 m upper arm what a seated
# person's table is for a 0.30 m one. Higher (0.39 m below, as before), the elbow hung at the
# table top and the forearm crossed it whenever a hand reached forward with the arm posture of
# `home`, so demonstrations switched IK branch and the tasks could not be done with one.
  - {name: table, shape: box, size: [1.20, 0.70, 0.04], pose: {position: [0.0, 0.65, 0.10]}, color: [0.76, 0.6, 0.42, 1]}

# On the table top (z = 0.12). Cylinders stand on their base: centre at half height. The open
# box stands in front of the body, the bottle at the left behind the cylindrical box: out of
# the way of the other tasks' hands (in the middle, the box task's cube passed right over it).
# The bottle's cap lies apart at the right, as in seed 001's Bottle task: one hand takes the
# bottle, the other the cap, and they meet in front of the body to put the cap on.
objects:
  - {name: cylindrical_box, shape: cylinder, radius: 0.045, length: 0.12, pose: {position: [-0.22, 0.52, 0.18]}, color: [0.8, 0.2, 0.2, 1]}
  - {name: soda_can, shape: cylinder, radius: 0.033, length: 0.122, pose: {position: [0.22, 0.52, 0.181]}, color: [0.85, 0.85, 0.9, 1]}
  - {name: glass, shape: cylinder, radius: 0.035, length: 0.11, pose: {position: [0.0, 0.46, 0.175]}, color: [0.7, 0.85, 0.95, 0.5]}
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], pose: {position: [0.20, 0.64, 0.145]}, color: [0.2, 0.6, 0.3, 1]}
  - {name: open_box, shape: box, size: [0.16, 0.12, 0.08], pose: {position: [-0.12, 0.70, 0.16]}, color: [0.6, 0.45, 0.3, 1]}
  - {name: bottle, shape: cylinder, radius: 0.035, length: 0.22, pose: {position: [-0.40, 0.64, 0.23]}, color: [0.2, 0.5, 0.3, 0.8]}
  - {name: cap, shape: cylinder, radius: 0.016, length: 0.02, pose: {position: [0.30, 0.60, 0.13]}, color: [0.9, 0.9, 0.2, 1]}

# The bottle and its cap meet only in the hands (the Bottle task's goal, whose checks leave both
# out): they are never checked against each other.
allowed_collisions:
  - [bottle, cap]
# the thumb's proximal capsule covers its joint, which the palm box covers too (as hand_arm/)
  - [left/palm, left/link_14.0]
  - [right/palm, right/link_14.0]

# Found with scripts/find_configurations.py: this project's UR5 IK, collision-free, reachable
# from home by a short plan, the elbow nearest to where a relaxed human elbow hangs. Hands: approach forward, thumbs inward.
# The tasks' start and goal configurations are on the IK branch of `home` for both arms (the
# solution nearest home): a person does not flip an elbow or wrist within a task. Each grasp is
# the seed-001 grasp with the smallest tilt or turn (<= 0.45 rad) that keeps that branch free of
# collisions over the task's whole start/goal area (scripts/home_branch_configurations.cpp).
configurations:
  home: {left: [2.4386, -1.6908, -2.5076, -1.8221, -0.9351, -2.5374, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [-2.4386, -1.4508, 2.5076, -1.3195, 0.9351, 2.5374, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}
  # Assembly: grasp the cylindrical box and the soda can, bring them to a pre-assembly pose
  assembly_start: {left: [2.3707, -1.4940, -2.0119, -2.6399, -0.8820, -2.4494, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [-2.3874, -1.6295, 2.0186, -0.5284, 0.8654, 2.4524, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}
  assembly_goal: {left: [2.3368, -1.7424, -2.5089, -2.2896, -1.3923, -2.1711, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [-2.2649, -1.2184, 2.5476, -1.0741, 1.4619, 2.1896, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}
  # Pouring: grasp the glass and the can, pour from above the glass
  pouring_start: {left: [2.6583, -1.9007, -2.2355, -1.7282, -0.8574, -2.6920, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [-2.3316, -1.6381, 2.0903, -0.6971, 1.0388, 2.5052, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}
  pouring_goal: {left: [2.7896, -1.9421, -1.9301, -2.9112, -0.3592, -1.9377, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [-2.3348, -1.2391, 2.2988, -0.5238, 1.4547, 2.1107, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}
  # Box: the left hand holds the box cover, the right the cube; the cube goes into the box
  box_start: {left: [2.2959, -1.7044, -2.0915, -2.4872, -0.8456, -2.3562, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [-2.3511, -1.4705, 1.9995, -0.5290, 0.7905, 2.3562, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}
  box_goal: {left: [1.8161, -1.9227, -2.2347, -1.4817, -1.9675, -2.3030, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [-2.2183, -0.5557, 1.6138, -1.5044, 1.7591, 2.3234, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}
  # Bottle (no demonstration in seed 001, Section VI-B): grasp the bottle (left) and its cap
  # (right, from above), bring the cap onto the bottle's mouth at chest height
  bottle_start: {left: [1.8420, -1.5369, -1.7774, -2.7579, -1.5162, -2.3907, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [-2.0001, -1.6721, 1.7948, -0.0066, 1.7068, 2.2613, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}
  bottle_goal: {left: [2.3506, -2.0571, -2.3546, -1.2335, -1.6140, -2.6141, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [-2.2776, -0.5890, 2.4389, -2.1404, 1.6113, 2.1328, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}
  # Free movement: from rest to the hands raised wide
  free_start: {left: [2.4386, -1.6908, -2.5076, -1.8221, -0.9351, -2.5374, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [-2.4386, -1.4508, 2.5076, -1.3195, 0.9351, 2.5374, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}
  free_goal: {left: [-2.8374, -1.6778, 2.7616, -1.4902, 0.5569, -1.9831, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2], right: [2.8374, -1.4638, -2.7616, -1.6514, -0.5569, 1.9831, 0.0, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2, 0.0, 0.2, 0.2, 0.2]}

