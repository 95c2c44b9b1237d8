#include "core/geometry/tessellation.h"

#include "core/geometry/mesh_loader.h"
#include "core/geometry/shape.h"

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>

namespace sinergia::geometry {
namespace {

constexpr int kSegments = 24;
constexpr double kPi = 3.14159265358979323846;

class Builder {
public:
    void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
    {
        Eigen::Vector3d n = (b - a).cross(c - a);
        const double norm = n.norm();
        if (norm < 1e-15) return;
        n /= norm;
        vertex(a, n);
        vertex(b, n);
        vertex(c, n);
    }
    void smoothTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& na, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& nb, const Eigen::Vector3d& c, const Eigen::Vector3d& nc)
    {
        vertex(a, na);
        vertex(b, nb);
        vertex(c, nc);
    }
    void quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d)
    {
        triangle(a, b, c);
        triangle(a, c, d);
    }
    std::shared_ptr<RenderMesh> take() { return std::make_shared<RenderMesh>(std::move(m_mesh)); }

private:
    void vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n)
    {
        for (int i = 0; i < 3; ++i) m_mesh.vertices.push_back(static_cast<float>(p[i]));
        for (int i = 0; i < 3; ++i) m_mesh.vertices.push_back(static_cast<float>(n[i]));
    }
    RenderMesh m_mesh;
};

void box(Builder& b, const Eigen::Vector3d& size)
{
    const Eigen::Vector3d h = size / 2;
    auto p = [&](int x, int y, int z) { return Eigen::Vector3d(x * h.x(), y * h.y(), z * h.z()); };
    b.quad(p(1, -1, -1), p(1, 1, -1), p(1, 1, 1), p(1, -1, 1));
    b.quad(p(-1, 1, -1), p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1));
    b.quad(p(1, 1, -1), p(-1, 1, -1), p(-1, 1, 1), p(1, 1, 1));
    b.quad(p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1));
    b.quad(p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1));
    b.quad(p(-1, 1, -1), p(1, 1, -1), p(1, -1, -1), p(-1, -1, -1));
}

Eigen::Vector3d ring(int i, double radius, double z)
{
    const double a = 2 * kPi * i / kSegments;
    return {radius * std::cos(a), radius * std::sin(a), z};
}

/// The side of a cylinder from z0 to z1, with smooth normals, and flat caps when asked.
void cylinder(Builder& b, double radius, double z0, double z1, bool caps)
{
    for (int i = 0; i < kSegments; ++i) {
        const Eigen::Vector3d a0 = ring(i, radius, z0), a1 = ring(i + 1, radius, z0);
        const Eigen::Vector3d b0 = ring(i, radius, z1), b1 = ring(i + 1, radius, z1);
        const Eigen::Vector3d n0 = ring(i, 1, 0), n1 = ring(i + 1, 1, 0);
        b.smoothTriangle(a0, n0, a1, n1, b1, n1);
        b.smoothTriangle(a0, n0, b1, n1, b0, n0);
        if (caps) {
            b.triangle(Eigen::Vector3d(0, 0, z1), b0, b1);
            b.triangle(Eigen::Vector3d(0, 0, z0), a1, a0);
        }
    }
}

/// A sphere (or the half above/below `centre` when `half` is +1/-1) of `radius` around (0, 0, centre).
void sphere(Builder& b, double radius, double centre, int half)
{
    const int rings = 12;
    const int from = half > 0 ? rings / 2 : 0, to = half < 0 ? rings / 2 : rings;
    auto point = [&](int ring, int seg) {
        const double theta = kPi * ring / rings - kPi / 2;  // -pi/2 .. pi/2
        const double phi = 2 * kPi * seg / kSegments;
        return Eigen::Vector3d(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), std::sin(theta));
    };
    const Eigen::Vector3d c(0, 0, centre);
    for (int r = from; r < to; ++r) {
        for (int s = 0; s < kSegments; ++s) {
            const Eigen::Vector3d n00 = point(r, s), n01 = point(r, s + 1), n10 = point(r + 1, s), n11 = point(r + 1, s + 1);
            if (r > 0) b.smoothTriangle(c + radius * n00, n00, c + radius * n01, n01, c + radius * n11, n11);
            if (r + 1 < rings) b.smoothTriangle(c + radius * n00, n00, c + radius * n11, n11, c + radius * n10, n10);
        }
    }
}

void mesh(Builder& b, const geometry::Shape& shape)
{
    const auto triangles = geometry::loadTriangleMesh(shape.meshPath, shape.meshScale);
    for (const Eigen::Vector3i& t : triangles->triangles)
        b.triangle(triangles->vertices[size_t(t[0])], triangles->vertices[size_t(t[1])], triangles->vertices[size_t(t[2])]);
}

}  // namespace

std::shared_ptr<const RenderMesh> tessellate(const geometry::Shape& shape)
{
    Builder b;
    switch (shape.kind) {
    case geometry::ShapeKind::Box: box(b, shape.size); break;
    case geometry::ShapeKind::Cylinder: cylinder(b, shape.radius, -shape.length / 2, shape.length / 2, true); break;
    case geometry::ShapeKind::Sphere: sphere(b, shape.radius, 0, 0); break;
    case geometry::ShapeKind::Capsule:
        cylinder(b, shape.radius, -shape.length / 2, shape.length / 2, false);
        sphere(b, shape.radius, shape.length / 2, +1);
        sphere(b, shape.radius, -shape.length / 2, -1);
        break;
    case geometry::ShapeKind::Mesh: mesh(b, shape); break;
    }
    return b.take();
}

std::string shapeKey(const geometry::Shape& shape)
{
    std::ostringstream key;
    key.precision(9);
    key << geometry::shapeKindName(shape.kind) << ' ' << shape.size.transpose() << ' ' << shape.radius << ' ' << shape.length
        << ' ' << shape.meshPath << ' ' << shape.meshScale.transpose();
    return key.str();
}

}  // namespace sinergia::geometry
