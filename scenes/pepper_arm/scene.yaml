# Seed 002's circle experiment (S5.2) for Pepper's right arm: a virtual vertical wall ahead of
# the shoulder and the circle drawn on it, in the arm's world frame (at the shoulder, x forward,
# y left, z up; the wall is the plane x = wall.distance and the circle lies in its y-z plane).
# The subjects stood 40 cm from the wall. Scaled to Pepper's arm length L = 0.3562 m as
# SEED_SPECS S6.8 does: radius 0.25 L, the centre level with the shoulder, one revolution in
# 4 s, sampled at 100 Hz. Two of S6.8's values do not fit Pepper's limits and are changed:
# - the wall is 0.75 L = 0.267 m ahead, not 0.6 L = 0.214 m: the elbow bends at most 89.5 deg,
#   so the hand cannot come nearer than 0.252 m to the shoulder, and most of a circle on a wall
#   at 0.214 m (0.218-0.255 m from the shoulder) would be out of reach; at 0.267 m the circle
#   is 0.273-0.304 m away;
# - the centre is 0.05 m lateral (y = -0.05), not medial: RShoulderRoll cannot bring the upper
#   arm past the sagittal plane, and the virtual subjects miss a medial circle by 12.7 mm on
#   average (89 mm at worst) against 1.7 mm (13.5 mm) for the lateral one.
scene: pepper_arm
arm: pepper_right_arm.yaml
hanging: [1.55, -0.10, 0.0, 0.10, 0.0]   # rad: the arm hanging naturally, where every trial starts
wall: {distance: 0.26715, size: [0.01, 1.0, 1.0]}   # m: thickness, width, height
circle: {centre: [0.26715, -0.05, 0.0], radius: 0.08905, period: 4.0, rate: 100}
