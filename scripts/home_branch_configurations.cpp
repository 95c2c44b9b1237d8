// Writes the tasks' start and goal configurations of a dual-arm scene with both arms on the IK
// branch of `home` (the solution nearest home: a person does not flip an elbow or a wrist
// within a task), free of collisions in the task's scene over its whole start/goal area (24
// poses drawn in it). Where the grasp itself does not allow that, the smallest change of it
// that does: raise (up to 0.12 m), tilt (up to 0.9 rad) or turn (up to 0.6 rad) about the tcp.
// Used for scenes/dual_arm/scene.yaml (after moving the table and objects 0.10 m down):
//
//   g++ -O2 -std=c++17 -I. -Ibuild/core/generated -isystem /usr/include/eigen3 \
//       scripts/home_branch_configurations.cpp -o build/home_branch_configurations \
//       <the libraries sinergia-cli links, from `ninja -C build -t commands app/sinergia-cli`>
//   build/home_branch_configurations scenes/dual_arm/scene.yaml 0.005 \
//       assembly_start:0:0,0,-0.10 assembly_start:1:0,0,-0.10 ... box_goal:1:0.13,0,-0.10
//
// Arguments: SCENE CLEARANCE [NAME:HAND:dx,dy,dz]...; a shift moves that hand's pose of the named
// configuration (world frame, m) before the search. CLEARANCE [m]: least distance to the scene
// (0.005). Prints the configurations as scene YAML lines; the changes made, on stderr.
#include <cstdio>
#include <iostream>
#include <random>

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/scene/hand_chains.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"
using namespace sinergia;
const scene::Scene* S;
scene::HandChains* C;
Eigen::VectorXd HOME;
model::Ur5Joints armOf(int h, const Eigen::VectorXd& q) {
    const auto& r = S->robots()[size_t(C->robot(h))];
    model::Ur5Joints j;
    for (int i = 0; i < 6; ++i) j[size_t(i)] = q[r.dofOffset + C->arm(h).dofIndices()[size_t(i)]];
    return j;
}
void place(int h, const model::Ur5Joints& j, Eigen::VectorXd& q) {
    const auto& r = S->robots()[size_t(C->robot(h))];
    for (int i = 0; i < 6; ++i) q[r.dofOffset + C->arm(h).dofIndices()[size_t(i)]] = j[size_t(i)];
}
bool homeBranch(int h, const Eigen::Isometry3d& tcp, model::Ur5Joints& out) {
    const auto& r = S->robots()[size_t(C->robot(h))];
    auto ref = armOf(h, HOME);
    auto sols = C->arm(h).solve(r.base.inverse() * tcp, ref);
    double best = 1e9;
    for (auto& s : sols) {
        double d = 0;
        for (int i = 0; i < 6; ++i) d += std::abs(s[size_t(i)] - ref[size_t(i)]);
        if (d < best) {
            best = d;
            out = s;
        }
    }
    return best < 5.0;
}
int main(int argc, char** argv) {
    auto scene = scene::loadScene(argv[1]);
    S = scene.get();
    scene::HandChains chains(*scene, "tcp");
    C = &chains;
    HOME = *scene->namedConfiguration("home");
    double clearance = argc > 2 ? atof(argv[2]) : 0.01;
    for (const auto& task : scene->tasks()) {
        if (task.freeMovement) continue;
        collision::CollisionWorld world(scene->forTask(task));
        collision::CollisionContext ctx(world);
        for (int phase = 0; phase < 2; ++phase) {
            const std::string name = phase ? task.goalConfiguration : task.startConfiguration;
            const auto& area = phase ? task.goalArea : task.startArea;
            Eigen::VectorXd q = *scene->namedConfiguration(name);
            // the other arm first on the home branch when it can be
            for (int h = 0; h < 2; ++h) {
                model::Ur5Joints j;
                if (homeBranch(h, chains.handPose(h, q), j)) place(h, j, q);
            }
            std::array<Eigen::Isometry3d, 2> original{chains.handPose(0, q), chains.handPose(1, q)};
            for (int a = 3; a < argc; ++a) {
                std::string arg = argv[a];
                auto c1 = arg.find(':'), c2 = arg.find(':', c1 + 1);
                if (arg.substr(0, c1) != name) continue;
                int hh = std::stoi(arg.substr(c1 + 1, c2 - c1 - 1));
                double dx, dy, dz;
                sscanf(arg.c_str() + c2 + 1, "%lf,%lf,%lf", &dx, &dy, &dz);
                original[size_t(hh)].translation() += Eigen::Vector3d(dx, dy, dz);
            }
            for (int pass = 0; pass < 2; ++pass)
                for (int h = 0; h < 2; ++h) {
                    const double clear = pass ? clearance : 0.0001;
                    const Eigen::Isometry3d base = original[size_t(h)];
                    struct Cand {
                        double cost, dz, pitch, yaw;
                    };
                    std::vector<Cand> cands;
                    for (double dz : {0.0, 0.02, 0.04, 0.06, 0.08, 0.10, 0.12})
                        for (double pitch :
                             {0.0, 0.15, -0.15, 0.3, -0.3, 0.45, -0.45, 0.6, -0.6, 0.75, -0.75, 0.9, -0.9})
                            for (double yaw : {0.0, 0.2, -0.2, 0.4, -0.4, 0.6, -0.6})
                                cands.push_back({dz * 10 + std::abs(pitch) + std::abs(yaw), dz, pitch, yaw});
                    std::sort(cands.begin(), cands.end(), [](auto& a, auto& b) { return a.cost < b.cost; });
                    bool done = false;
                    for (auto& c : cands) {
                        Eigen::Isometry3d p = base;
                        p.translation().z() += c.dz;
                        // tilt about the hand's lateral axis seen in the world (x), turn about z
                        p.linear() =
                            Eigen::AngleAxisd(c.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                            Eigen::AngleAxisd(h ? -c.pitch : c.pitch, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                            base.linear();
                        std::mt19937 rng(7);
                        bool ok = true;
                        double minD = 1e9;
                        for (int k = 0; k < 24 && ok; ++k) {
                            Eigen::Isometry3d t =
                                k == 0 ? p : scene::perturbPose(p, area[size_t(h)], task.rotationSpread, rng);
                            model::Ur5Joints j;
                            if (!homeBranch(h, t, j)) {
                                ok = false;
                                break;
                            }
                            Eigen::VectorXd qq = q;
                            place(h, j, qq);
                            if (!S->withinLimits(qq)) {
                                ok = false;
                                break;
                            }
                            auto d = ctx.minimumDistance(qq);
                            minD = std::min(minD, d.distance);
                            if (d.distance < clear) ok = false;
                        }
                        if (ok) {
                            model::Ur5Joints j;
                            homeBranch(h, p, j);
                            place(h, j, q);
                            done = true;
                            if (pass)
                                fprintf(stderr, "%s hand %d: dz=%.2f pitch=%.2f yaw=%.2f minD=%.3f\n", name.c_str(), h,
                                        c.dz, c.pitch, c.yaw, minD);
                            break;
                        }
                    }
                    if (!done && pass) fprintf(stderr, "%s hand %d: NO home-branch grasp\n", name.c_str(), h);
                }
            printf("  %s: {left: [", name.c_str());
            auto l = armOf(0, q);
            for (int i = 0; i < 6; ++i) printf("%s%.4f", i ? ", " : "", l[size_t(i)]);
            printf("], right: [");
            auto r = armOf(1, q);
            for (int i = 0; i < 6; ++i) printf("%s%.4f", i ? ", " : "", r[size_t(i)]);
            printf("]}\n");
        }
    }
}
