#pragma once

#include <atomic>
#include <chrono>
#include <memory>

namespace sinergia {

/// Why a long operation was asked to stop.
enum class StopReason { None, Cancelled, Deadline };

/// Shared cancel flag plus an optional deadline. A StopSource owns it; any number of
/// StopTokens observe it from any thread. Cheap to copy.
class StopToken {
public:
    /// A token that never stops.
    StopToken();

    /// Cancelled by its source, or past its deadline.
    bool stopRequested() const { return reason() != StopReason::None; }
    StopReason reason() const;

    /// A token that also stops after `seconds` from now (the earlier of both deadlines); a limit
    /// of a century or more adds no deadline.
    StopToken withTimeLimit(double seconds) const;

private:
    friend class StopSource;
    using Clock = std::chrono::steady_clock;
    std::shared_ptr<const std::atomic<bool>> m_cancelled;
    Clock::time_point m_deadline = Clock::time_point::max();
};

/// The cancelling side of a StopToken.
class StopSource {
public:
    StopSource();
    void requestStop() { m_cancelled->store(true, std::memory_order_relaxed); }
    bool stopRequested() const { return m_cancelled->load(std::memory_order_relaxed); }
    StopToken token() const;

private:
    std::shared_ptr<std::atomic<bool>> m_cancelled;
};

}  // namespace sinergia
