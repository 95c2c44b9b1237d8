// core/geometry: pose helpers and tessellation.

#include "core/geometry/pose.h"
#include "core/geometry/shape.h"
#include "core/geometry/tessellation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sinergia::geometry {
namespace {

// URDF's convention, R = Rz(yaw) Ry(pitch) Rx(roll), and its inverse away from gimbal lock.
TEST(Pose, RollPitchYawRoundTrips)
{
    EXPECT_TRUE((rotationFromRpy(0, 0, M_PI / 2) * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
    EXPECT_TRUE((rotationFromRpy(M_PI / 2, 0, 0) * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), pitch(-1.5, 1.5);
    for (int i = 0; i < 100; ++i) {
        const Eigen::Vector3d rpy(angle(rng), pitch(rng), angle(rng));
        const Eigen::Matrix3d r = rotationFromRpy(rpy[0], rpy[1], rpy[2]);
        EXPECT_TRUE(r.isUnitary(1e-12));
        EXPECT_TRUE(rpyFromRotation(r).isApprox(rpy, 1e-9)) << rpy.transpose();
    }
    const Eigen::Isometry3d pose = poseFromXyzRpy({1, 2, 3}, {0.1, 0.2, 0.3});
    EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
    EXPECT_TRUE(pose.linear().isApprox(rotationFromRpy(0.1, 0.2, 0.3)));
}

// Triangles with unit, outward normals on the shape's surface; equal shapes share a key.
TEST(Tessellation, PrimitivesHaveOutwardUnitNormalsOnTheirSurface)
{
    Shape box;
    box.kind = ShapeKind::Box;
    box.size = Eigen::Vector3d(0.2, 0.4, 0.6);
    const auto boxMesh = tessellate(box);
    EXPECT_EQ(boxMesh->vertexCount(), 36);
    Shape sphere;
    sphere.kind = ShapeKind::Sphere;
    sphere.radius = 0.3;
    const auto sphereMesh = tessellate(sphere);
    ASSERT_GT(sphereMesh->vertexCount(), 0);
    for (const auto& [shape, mesh] : {std::pair{&box, boxMesh}, std::pair{&sphere, sphereMesh}}) {
        ASSERT_EQ(mesh->vertexCount() % 3, 0);
        for (int v = 0; v < mesh->vertexCount(); ++v) {
            const Eigen::Vector3f p(mesh->vertices[size_t(6 * v)], mesh->vertices[size_t(6 * v + 1)], mesh->vertices[size_t(6 * v + 2)]);
            const Eigen::Vector3f n(mesh->vertices[size_t(6 * v + 3)], mesh->vertices[size_t(6 * v + 4)], mesh->vertices[size_t(6 * v + 5)]);
            EXPECT_NEAR(n.norm(), 1.0f, 1e-4f);
            EXPECT_GT(n.dot(p), 0.0f) << "outward";
            if (shape == &sphere) EXPECT_NEAR(p.norm(), 0.3f, 1e-4f);
            else EXPECT_NEAR((p.cwiseAbs().cwiseQuotient(Eigen::Vector3f(0.1f, 0.2f, 0.3f))).maxCoeff(), 1.0f, 1e-5f);
        }
    }
    Shape same = box, other = box;
    other.size.x() = 0.25;
    EXPECT_EQ(shapeKey(box), shapeKey(same));
    EXPECT_NE(shapeKey(box), shapeKey(other));
}

}  // namespace
}  // namespace sinergia::geometry
