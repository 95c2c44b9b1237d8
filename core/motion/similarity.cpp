#include "core/motion/similarity.h"

#include <cassert>
#include <cmath>

namespace sinergia::motion {

double postureDistance(const ArmVector& robot, const ArmVector& human, const ArmVector& ranges)
{
    return (robot - human).cwiseQuotient(ranges).norm();
}

double postureSimilarity(const ArmVector& robot, const ArmVector& human, const ArmVector& ranges)
{
    return 1.0 / (1.0 + postureDistance(robot, human, ranges));
}

std::vector<double> similarityCurve(const std::vector<ArmVector>& robot, const std::vector<ArmVector>& human,
                                    const ArmVector& ranges)
{
    assert(robot.size() == human.size());
    std::vector<double> s;
    s.reserve(robot.size());
    for (size_t k = 0; k < robot.size(); ++k) s.push_back(postureSimilarity(robot[k], human[k], ranges));
    return s;
}

ArmVector curveDistancePerJoint(const std::vector<ArmVector>& robot, const std::vector<ArmVector>& human,
                                const ArmVector& ranges)
{
    assert(robot.size() == human.size());
    ArmVector sum = ArmVector::Zero();
    for (size_t k = 0; k < robot.size(); ++k) sum += (robot[k] - human[k]).cwiseAbs().cwiseQuotient(ranges);
    return robot.empty() ? sum : ArmVector(sum / double(robot.size()));
}

double curveDistance(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b)
{
    assert(a.size() == b.size());
    double sum = 0.0;
    for (size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).norm();
    return a.empty() ? 0.0 : sum / double(a.size());
}

MeanSd meanSd(const std::vector<double>& values)
{
    MeanSd r;
    r.count = values.size();
    if (values.empty()) return r;
    for (double v : values) r.mean += v;
    r.mean /= double(values.size());
    if (values.size() < 2) return r;
    double ss = 0.0;
    for (double v : values) ss += (v - r.mean) * (v - r.mean);
    r.sd = std::sqrt(ss / double(values.size() - 1));
    return r;
}

}  // namespace sinergia::motion
