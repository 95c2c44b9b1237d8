# The mobile dual-arm robot of seed 000, "Including base movements" (SEED_SPECS S5.2-S5.3): the
# dual-UR5 torso on a holonomic planar base, a round table and two cylinders on pedestals.
#
# World frame at the table centre on the floor, z up. The demonstrations' targets stand on the
# table's -x side (theta_t = 0): the stand point faces the table from -x, the pedestals stand
# 0.35 m either side of it at the table edge. A target azimuth theta_t turns them about the
# table; joint tables of the mobile base are expressed with theta_t = 0 (core/base), so that
# a robot facing the table has yaw = its polar angle, away from the +-pi seam of base_yaw.
# The pedestals' top heights are h_l = h_r = 1.0 m here; the study moves them per query
# (h_l, h_r in {1, 1.5} m). Values marked [C] are SEED_SPECS choices.
scene: mobile_base
description: A dual-UR5 torso on a holonomic base before a round table with two cylinders on pedestals
motion_resolution: 0.01   # rad and m: largest joint (or base) change between two checked states (S5.6)

robots:
  - name: mobile
    urdf: ../robots/mobile_dual_ur5.urdf
    base: {position: [0, 0, 0], rpy: [0, 0, 0]}

obstacles:
  # round table, radius 0.5 m [C], top 0.75 m above the floor
  - {name: table, shape: cylinder, radius: 0.5, length: 0.04, pose: {position: [0, 0, 0.73]}, color: [0.76, 0.6, 0.42, 1]}
  - {name: table_leg, shape: cylinder, radius: 0.06, length: 0.71, pose: {position: [0, 0, 0.355]}, color: [0.5, 0.4, 0.3, 1]}
  # pedestals: floor columns at the table edge, 0.35 m either side of the stand point [C]; top at h
  - {name: left_pedestal, shape: cylinder, radius: 0.04, length: 1.0, pose: {position: [-0.5, 0.35, 0.5]}, color: [0.35, 0.35, 0.4, 1]}
  - {name: right_pedestal, shape: cylinder, radius: 0.04, length: 1.0, pose: {position: [-0.5, -0.35, 0.5]}, color: [0.35, 0.35, 0.4, 1]}

objects:
  # the cylinders the hands reach for: 6 cm diameter, 12 cm tall [C], standing on the pedestals
  - {name: left_cylinder, shape: cylinder, radius: 0.03, length: 0.12, pose: {position: [-0.5, 0.35, 1.06]}, color: [0.8, 0.2, 0.2, 1]}
  - {name: right_cylinder, shape: cylinder, radius: 0.03, length: 0.12, pose: {position: [-0.5, -0.35, 1.06]}, color: [0.2, 0.4, 0.8, 1]}

# Each hand grasps its own cylinder: at the grasp (the queries' goal) the palm and fingers touch
# it, as a grasped object does (the other cylinder, the pedestals and the table stay obstacles
# for both hands). Without this no grasp projects onto a sector's B_p free of contact (the palm
# is 5 mm from the cylinder), and the planners would be compared on reaching into the object.
allowed_collisions:
  - [mobile/left_palm, left_cylinder]
  - [mobile/left_fingers, left_cylinder]
  - [mobile/right_palm, right_cylinder]
  - [mobile/right_fingers, right_cylinder]

configurations:
  # at the stand point (1.25 m from the table centre, facing it), the arms as the walker holds
  # them at the start of a walk; the window opens here
  home: {mobile: [-1.25, 0.0, 0.0, -0.8566, -2.0757, 1.8583, -0.7858, 1.0031, -2.4431, 0.8192, -1.1120, -1.8578, -2.3286, -1.0742, 2.5003]}
