#include "core/demos/mapping_report.h"

#include <algorithm>
#include <string>
#include <vector>

namespace sinergia::demos {

nlohmann::json mappingSummaryJson(const MappingResult& result, std::size_t listed)
{
    nlohmann::json reasons = nlohmann::json::object();
    for (int r = 0; r < kSplitReasons; ++r) reasons[splitReasonName(SplitReason(r))] = result.splitsBy[size_t(r)];
    nlohmann::json json = {{"samples", result.samples},       {"mapped", result.mapped},
                           {"dropped", result.dropped},       {"unreachable", result.unreachable},
                           {"in_collision", result.inCollision}, {"adjusted_values", result.adjusted},
                           {"runs", result.runs},             {"splits", result.splits},
                           {"split_reasons", reasons},        {"largest_step_rad", result.largestStep}};
    if (!result.unreachableIds.empty())
        json["first_unreachable_samples"] = std::vector<long long>(
            result.unreachableIds.begin(), result.unreachableIds.begin() + long(std::min(listed, result.unreachableIds.size())));
    if (!result.splitList.empty()) {
        nlohmann::json splits = nlohmann::json::array();
        for (size_t i = 0; i < std::min(listed, result.splitList.size()); ++i) {
            const RunSplit& split = result.splitList[i];
            nlohmann::json entry = {{"sample", split.sampleId}, {"operator", split.operatorId}, {"execution", split.execution},
                                    {"reason", splitReasonName(split.reason)}};
            if (split.hand >= 0) entry["arm"] = split.hand == 0 ? "left" : "right";
            if (!split.joint.empty()) {
                entry["joint"] = split.joint;
                entry["step_rad"] = split.step;
            }
            splits.push_back(entry);
        }
        json["first_splits"] = splits;
    }
    return json;
}

std::string mappingSummaryText(const MappingResult& result)
{
    std::string text = std::to_string(result.mapped) + " of " + std::to_string(result.samples) + " samples in " +
                       std::to_string(result.runs) + (result.runs == 1 ? " run" : " runs");
    if (result.splits > 0) {
        text += " (" + std::to_string(result.splits) + (result.splits == 1 ? " split:" : " splits:");
        bool first = true;
        for (int r = 0; r < kSplitReasons; ++r)
            if (result.splitsBy[size_t(r)] > 0) {
                text += std::string(first ? " " : ", ") + std::to_string(result.splitsBy[size_t(r)]) + " " + splitReasonName(SplitReason(r));
                first = false;
            }
        text += ")";
    }
    return text;
}

}  // namespace sinergia::demos
