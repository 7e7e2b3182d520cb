#pragma once
// Whether this test executable was built for the sanitizer job (scripts/test-sanitizers.sh,
// FOLDKIT_SANITIZE=ON). Code runs 5-20 times slower there; a test whose sanitizer value is in
// running the code paths, not in repeating them thousands of times, may do fewer rounds.
// Never used to loosen a check: the normal build keeps the full test.

namespace foldkit::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizerBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitizerBuild = true;
#else
inline constexpr bool kSanitizerBuild = false;
#endif
#else
inline constexpr bool kSanitizerBuild = false;
#endif

}  // namespace foldkit::test
