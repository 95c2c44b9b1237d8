#pragma once

namespace sinergia::test {

/// How much longer a test gives a planner that must find a path within a time limit: the
/// sanitizers' instrumented code runs several times slower (GCC and Clang define
/// __SANITIZE_ADDRESS__ or __SANITIZE_THREAD__ under -fsanitize=address or thread). Figures
/// that a test compares are unaffected.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr double kTimeScale = 10.0;
#else
inline constexpr double kTimeScale = 1.0;
#endif

}  // namespace sinergia::test
