#pragma once
// Whether this build runs under AddressSanitizer (make test-asan). Its
// shadow memory takes terabytes of address space, so a test that caps
// RLIMIT_AS cannot cap it there; those tests rely on ASan's own cap instead
// (ASAN_OPTIONS=max_allocation_size_mb, set by the Makefile's test-asan).
namespace hairlod::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace hairlod::test
