#pragma once

namespace sinergia {

/// Resets the process's peak resident set size (Linux /proc/self/clear_refs), so that a
/// following peakResidentMegabytes() measures the peak of one operation. Returns false
/// when the kernel does not allow it (the peak is then the process's lifetime peak).
bool resetPeakResidentMemory();

/// Peak resident set size of the process [MiB] (VmHWM), or 0 when unavailable.
double peakResidentMegabytes();

}  // namespace sinergia
