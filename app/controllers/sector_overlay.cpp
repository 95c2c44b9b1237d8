#include "app/controllers/sector_overlay.h"

#include "core/scene/scene.h"
#include "widgets/plots/sector_plot.h"

#include <algorithm>
#include <cmath>

namespace sinergia::app {
namespace {

/// Index of the scene joint named `name`, or of the one ending in "/name"; -1 when none.
int jointIndex(const scene::Scene& scene, const std::string& name)
{
    const auto& names = scene.jointNames();
    for (size_t i = 0; i < names.size(); ++i) {
        const std::string& n = names[i];
        if (n == name || (n.size() > name.size() && n.compare(n.size() - name.size() - 1, std::string::npos, "/" + name) == 0))
            return int(i);
    }
    return -1;
}

}  // namespace

std::vector<widgets::ViewTrace> sectorOutlines(const synergy::SectorPartition& partition)
{
    std::vector<double> sum(partition.nodes.size(), 0.0);
    std::vector<int> count(partition.nodes.size(), 0);
    for (const auto& n : partition.neighbours()) {
        sum[size_t(n.a)] += n.likeness, sum[size_t(n.b)] += n.likeness;
        ++count[size_t(n.a)], ++count[size_t(n.b)];
    }
    std::vector<widgets::ViewTrace> out;
    for (int leaf : partition.leaves()) {
        const synergy::Sector& s = partition.nodes[size_t(leaf)];
        const QColor colour = plots::sectorLikenessColor(count[size_t(leaf)] ? sum[size_t(leaf)] / count[size_t(leaf)] : 1.0);
        widgets::ViewTrace t;
        auto add = [&](double rho, double phi) {
            double x = 0, y = 0;
            partition.frame.point(rho, phi, x, y);
            t.points.emplace_back(float(x), float(y), 0.005f);
            t.colors.push_back(colour);
        };
        const int steps = std::max(4, int(std::ceil((s.phi1 - s.phi0) / 0.05)));
        for (int k = 0; k <= steps; ++k) add(s.rho1, s.phi0 + (s.phi1 - s.phi0) * k / steps);
        for (int k = steps; k >= 0; --k) add(s.rho0, s.phi0 + (s.phi1 - s.phi0) * k / steps);
        add(s.rho1, s.phi0);
        out.push_back(std::move(t));
    }
    return out;
}

SectorOverlay loadSectorOverlay(const std::string& path)
{
    SectorOverlay overlay;
    auto partition = std::make_shared<synergy::SectorPartition>(synergy::readSectorPartitionJson(path));
    overlay.outlines = sectorOutlines(*partition);
    overlay.partition = std::move(partition);
    return overlay;
}

QString sectorStatus(const SectorOverlay& overlay, const scene::Scene& scene, const std::vector<double>& q)
{
    if (!overlay.partition || overlay.partition->nodes.empty()) return {};
    const auto& base = overlay.partition->baseJoints;
    const int ix = base.size() == 3 ? jointIndex(scene, base[0]) : jointIndex(scene, "base_x");
    const int iy = base.size() == 3 ? jointIndex(scene, base[1]) : jointIndex(scene, "base_y");
    if (ix < 0 || iy < 0 || std::max(ix, iy) >= int(q.size())) return {};
    double rho = 0, phi = 0;
    overlay.partition->frame.polar(q[size_t(ix)], q[size_t(iy)], rho, phi);
    const auto& rules = overlay.partition->rules;
    if (rho < rules.rhoMin || rho > rules.rhoMax || phi < rules.phiMin || phi > rules.phiMax) return QObject::tr("outside the sectors");
    const int leaf = overlay.partition->locate(rho, phi);
    return QObject::tr("sector %1 (p = %2)").arg(leaf).arg(overlay.partition->nodes[size_t(leaf)].basis.q);
}

widgets::ViewTrace basePathTrace(const scene::Scene& scene, const std::vector<Eigen::VectorXd>& waypoints)
{
    widgets::ViewTrace t;
    const int ix = jointIndex(scene, "base_x"), iy = jointIndex(scene, "base_y");
    if (ix < 0 || iy < 0) return t;
    for (const auto& q : waypoints) {
        if (q.size() <= std::max(ix, iy)) continue;
        t.points.emplace_back(float(q[ix]), float(q[iy]), 0.01f);
        t.colors.emplace_back(230, 120, 20);
    }
    return t;
}

}  // namespace sinergia::app
