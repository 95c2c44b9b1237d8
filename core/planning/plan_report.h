#pragma once

#include <nlohmann/json.hpp>

namespace sinergia::planning {

struct PlanResult;
struct TaskPlanResult;

/// The seeds' metrics of a run, as every planning command and the workbench report them.
nlohmann::json metricsJson(const PlanResult& result);
/// A task plan: status, metrics, dimension, PMDs, path in B_q, winner, threads, validity.
nlohmann::json taskPlanJson(const TaskPlanResult& result);

}  // namespace sinergia::planning
