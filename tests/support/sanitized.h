// Whether this unit is compiled with AddressSanitizer. Tests whose exact oracles or
// solvers run 20-1000x slower there take a smaller sample, still through every path
// (the plain build runs them in full).
#pragma once

namespace afpack::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace afpack::test
