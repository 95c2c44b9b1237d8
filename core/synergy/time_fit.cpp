#include "core/synergy/time_fit.h"

#include "core/common/atomic_file.h"
#include "core/common/json_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"

#include <Eigen/QR>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace sinergia::synergy {

std::vector<TimeRow> readTimeTable(const std::string& path, const LikenessMatrix* likeness)
{
    const CsvFile csv = readCsv(path);
    const int task = csv.column("task"), basis = csv.column("basis"), q = csv.column("q"), time = csv.column("time");
    const int l = csv.column("likeness");
    for (auto [index, name] : {std::pair{task, "task"}, std::pair{basis, "basis"}, std::pair{q, "q"}, std::pair{time, "time"}})
        if (index < 0) throw InputError(path, csv.headerLine, name, "missing column (need task, basis, q, time)");
    if (l < 0 && !likeness)
        throw InputError(path, csv.headerLine, "likeness", "no likeness column: give a likeness matrix too");
    auto lookup = [&](const std::string& a, const std::string& b, int line) {
        auto ia = std::find(likeness->tasks.begin(), likeness->tasks.end(), a);
        auto ib = std::find(likeness->tasks.begin(), likeness->tasks.end(), b);
        if (ia == likeness->tasks.end() || ib == likeness->tasks.end())
            throw InputError(path, line, "task/basis", "'" + a + "' or '" + b + "' is not in the likeness matrix");
        return likeness->values(ia - likeness->tasks.begin(), ib - likeness->tasks.begin());
    };
    std::vector<TimeRow> rows;
    for (size_t r = 0; r < csv.rows.size(); ++r) {
        TimeRow row;
        row.task = csv.rows[r][size_t(task)];
        row.basis = csv.rows[r][size_t(basis)];
        const double pmds = csv.number(r, q);
        if (pmds != std::floor(pmds) || pmds < 0 || pmds > limits::kMaxJoints)
            throw InputError(path, csv.lines[r], "q", "must be a whole number in [0, " + std::to_string(limits::kMaxJoints) + "]");
        row.q = static_cast<int>(pmds);
        row.time = csv.number(r, time);
        if (row.time < 0.0 || row.time > 1e9) throw InputError(path, csv.lines[r], "time", "must be in [0, 1e9] s");
        row.inFit = !(row.basis.empty() || row.basis == "none");
        if (row.inFit) row.likeness = l >= 0 ? csv.number(r, l) : lookup(row.task, row.basis, csv.lines[r]);
        if (row.inFit && !(row.likeness >= 0.0 && row.likeness <= 1.0))
            throw InputError(path, csv.lines[r], "likeness", "must be in [0, 1]");
        rows.push_back(row);
    }
    return rows;
}

TimeFit fitPlanningTime(std::vector<TimeRow> rows)
{
    const auto fitted = std::count_if(rows.begin(), rows.end(), [](const TimeRow& r) { return r.inFit; });
    if (fitted < 3) throw InputError("", 0, "rows", "a plane fit needs at least 3 cases with a basis");
    // eq. (8): per task, t-hat = (t - t_min) / (t_max - t_min)
    std::map<std::string, std::pair<double, double>> range;
    for (const auto& r : rows) {
        auto [it, inserted] = range.try_emplace(r.task, r.time, r.time);
        it->second.first = std::min(it->second.first, r.time);
        it->second.second = std::max(it->second.second, r.time);
    }
    Eigen::MatrixXd a(fitted, 3);
    Eigen::VectorXd y(fitted);
    Eigen::Index k = 0;
    for (auto& row : rows) {
        const auto [low, high] = range[row.task];
        row.normalisedTime = high > low ? (row.time - low) / (high - low) : 0.0;
        if (!row.inFit) continue;
        a.row(k) << 1.0, row.likeness, double(row.q);
        y[k++] = row.normalisedTime;
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    if (qr.rank() < 3) throw InputError("", 0, "rows", "the cases do not determine a plane (likeness and q are collinear)");
    const Eigen::Vector3d kappa = qr.solve(y);
    TimeFit fit;
    fit.kappa0 = kappa[0];
    fit.kappaL = kappa[1];
    fit.kappaQ = kappa[2];
    const double mean = y.mean();
    const double total = (y.array() - mean).square().sum();
    const double residual = (a * kappa - y).squaredNorm();
    fit.rSquared = total > 0 ? 1.0 - residual / total : 1.0;
    fit.rows = std::move(rows);
    return fit;
}

void writeTimeFitJson(const std::string& path, const TimeFit& fit)
{
    nlohmann::json json;
    json["kappa_0"] = fit.kappa0;
    json["kappa_L"] = fit.kappaL;
    json["kappa_q"] = fit.kappaQ;
    json["r_squared"] = fit.rSquared;
    json["rows"] = nlohmann::json::array();
    for (const auto& r : fit.rows)
        json["rows"].push_back({{"task", r.task}, {"basis", r.basis},
                                {"likeness", r.inFit ? nlohmann::json(r.likeness) : nlohmann::json(nullptr)}, {"q", r.q},
                                {"time", r.time}, {"t_hat", r.normalisedTime}, {"in_fit", r.inFit}});
    writeFileAtomically(path, dumpJson(json, 2) + "\n");
}

}  // namespace sinergia::synergy
