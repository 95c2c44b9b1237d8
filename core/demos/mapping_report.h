#pragma once

#include "core/demos/mapping.h"

#include <nlohmann/json.hpp>

#include <cstddef>

namespace sinergia::demos {

/// What a mapping did, as the CLI prints it and sessions keep it: samples, mapped, dropped,
/// unreachable and colliding counts, runs, splits (with the count per reason), the largest step
/// within a run [rad], and the first `listed` splits and unreachable samples.
nlohmann::json mappingSummaryJson(const MappingResult& result, std::size_t listed = 20);

/// One line for a log or a status bar: "54963 of 54979 samples in 34 runs (4 splits: 4 collision)".
std::string mappingSummaryText(const MappingResult& result);

}  // namespace sinergia::demos
