// FCL and Bullet agree on the bundled scenes, except within a stated distance margin.

#include "core/collision/bullet_checker.h"
#include "core/scene/scene_loader.h"

#include <gtest/gtest.h>

#include <random>

namespace sinergia::collision {
namespace {

/// Configurations near the named ones (a mix of free and colliding) and uniform ones.
std::vector<Eigen::VectorXd> configurations(const scene::Scene& scene, int count, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal(0.0, 0.4);
    std::vector<Eigen::VectorXd> out;
    for (int i = 0; i < count; ++i) {
        Eigen::VectorXd q(scene.dofCount());
        if (i % 2 == 0 && !scene.namedConfigurations().empty()) {
            q = scene.namedConfigurations()[size_t(i / 2) % scene.namedConfigurations().size()].second;
            for (Eigen::Index j = 0; j < q.size(); ++j) q[j] += normal(rng);
        } else {
            for (Eigen::Index j = 0; j < q.size(); ++j)
                q[j] = std::uniform_real_distribution<double>(scene.lowerLimits()[j], scene.upperLimits()[j])(rng);
        }
        out.push_back(q.cwiseMax(scene.lowerLimits()).cwiseMin(scene.upperLimits()));
    }
    return out;
}

/// The margin within which the two may disagree: FCL free but closer than it, or Bullet
/// colliding but shallower than it.
constexpr double kMargin = 0.005;  // [m]

void crossCheck(const std::string& file, int count)
{
    const auto scene = scene::loadScene(file);
    const CollisionWorld world(scene);
    CollisionContext fcl(world);
    BulletChecker bullet(world);
    bullet.setNearThreshold(kMargin);
    int colliding = 0, free = 0, withinMargin = 0;
    for (const auto& q : configurations(*scene, count, 11)) {
        const bool a = fcl.inCollision(q);
        const bool b = bullet.check(q).inCollision;
        if (a == b) {
            (a ? colliding : free) += 1;
            continue;
        }
        // FCL free but Bullet colliding: FCL must see them closer than the margin, or Bullet
        // shallower than it; FCL colliding but Bullet free: Bullet must see them that close
        const double distance = a ? 0.0 : fcl.minimumDistance(q).distance;
        const bool allowed = a ? bullet.closestDistance() < kMargin
                               : distance < kMargin || bullet.deepestPenetration() < kMargin;
        EXPECT_TRUE(allowed) << file << ": FCL " << a << ", Bullet " << b << ", FCL distance " << distance
                             << ", Bullet closest " << bullet.closestDistance();
        ++withinMargin;
    }
    ::testing::Test::RecordProperty("agree_colliding", colliding);
    ::testing::Test::RecordProperty("agree_free", free);
    ::testing::Test::RecordProperty("disagree_within_margin", withinMargin);
    EXPECT_GT(colliding, count / 10);
    EXPECT_GT(free, count / 10);
    EXPECT_LE(withinMargin, count / 20) << "disagreements are rare";
}

TEST(BulletCrossCheck, DualArmScene) { crossCheck(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml", 400); }
TEST(BulletCrossCheck, SingleArmScene) { crossCheck(SINERGIA_SOURCE_DIR "/scenes/single_arm/scene.yaml", 400); }

}  // namespace
}  // namespace sinergia::collision
