#pragma once

#include <nlohmann/json.hpp>

namespace sinergia::planning {
struct PlanResult;
struct TaskPlanResult;
}  // namespace sinergia::planning

namespace sinergia::cli {

/// The seeds' metrics of a run, as every planning command prints them.
nlohmann::json metricsJson(const planning::PlanResult& result);
/// A task plan: status, metrics, dimension, PMDs, path in B_q, winner, threads, validity.
nlohmann::json taskPlanJson(const planning::TaskPlanResult& result);

}  // namespace sinergia::cli
