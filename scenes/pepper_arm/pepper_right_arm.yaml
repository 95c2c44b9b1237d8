# Pepper's right arm as the modified (Craig) DH table of seed 002, Table 4: each row is
# (alpha_{i-1} [rad], a_{i-1} [m], d_i [m]) with theta_i = q_i + offset [rad]. Written here from
# the public Pepper 1.0 URDF (ros-naoqi/pepper_robot, Apache-2.0), kinematics only:
# L_u = 0.1812 m (RElbowYaw's origin), L_f = 0.15 m (RWristYaw's), L_t = 0.025 m (RHand's); the
# joints' names and limits are the URDF's. The offsets make q the URDF's joint values. The
# URDF's 0.015 m elbow offset and -9 deg elbow pitch are not in the table (seed 002 ignores them).
# World frame: at the shoulder, x forward, y left, z up (the torso's axes); `base` is
# world <- DH frame 0 (z0 along the pitch axis y). Link masses [kg] for the potential-energy
# baselines (upper arm, forearm, hand; SEED_SPECS S6.10).
arm: pepper_right_arm
base: {position: [0.0, 0.0, 0.0], rpy: [1.5707963267948966, 0.0, 3.141592653589793]}
dh:
  - {joint: RShoulderPitch, alpha: 0.0, a: 0.0, d: 0.0, offset: 0.0, lower: -2.08567, upper: 2.08567}
  - {joint: RShoulderRoll, alpha: -1.5707963267948966, a: 0.0, d: 0.0, offset: -1.5707963267948966, lower: -1.56207, upper: -0.00872665}
  - {joint: RElbowYaw, alpha: 1.5707963267948966, a: 0.0, d: 0.1812, offset: 3.141592653589793, lower: -2.08567, upper: 2.08567}
  - {joint: RElbowRoll, alpha: 1.5707963267948966, a: 0.0, d: 0.0, offset: 0.0, lower: 0.00872665, upper: 1.56207}
  - {joint: RWristYaw, alpha: -1.5707963267948966, a: 0.0, d: 0.15, offset: 0.0, lower: -1.82387, upper: 1.82387}
tool: {alpha: 0.0, a: 0.0, d: 0.025}
masses: [0.30, 0.20, 0.15]
