#include "core/common/stop_token.h"

namespace sinergia {

StopToken::StopToken() : m_cancelled(std::make_shared<const std::atomic<bool>>(false)) {}

StopReason StopToken::reason() const
{
    if (m_cancelled->load(std::memory_order_relaxed)) return StopReason::Cancelled;
    if (m_deadline != Clock::time_point::max() && Clock::now() >= m_deadline)
        return StopReason::Deadline;
    return StopReason::None;
}

StopToken StopToken::withTimeLimit(double seconds) const
{
    StopToken limited = *this;
    // a limit beyond a century is no limit (and would overflow the clock's range)
    if (!(seconds < 3.15e9)) return limited;
    auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(seconds));
    if (deadline < limited.m_deadline) limited.m_deadline = deadline;
    return limited;
}

StopSource::StopSource() : m_cancelled(std::make_shared<std::atomic<bool>>(false)) {}

StopToken StopSource::token() const
{
    StopToken token;
    token.m_cancelled = m_cancelled;
    return token;
}

}  // namespace sinergia
