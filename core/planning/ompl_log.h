#pragma once

#include <functional>
#include <string>

namespace sinergia::planning {

enum class LogLevel { Debug, Info, Warning, Error };

/// Where OMPL's messages go: routed through this sink (the CLI prints warnings and errors
/// to stderr; the GUI shows them in its log dock). Messages below `minimum` are dropped.
/// OMPL's complaint about re-seeding its generator between runs is dropped too: Sinergia
/// re-seeds on purpose before each run (see planMotion).
void setOmplLogSink(std::function<void(LogLevel, const std::string&)> sink, LogLevel minimum = LogLevel::Warning);

}  // namespace sinergia::planning
