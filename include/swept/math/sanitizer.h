// Whether this build runs under AddressSanitizer (GCC's or clang's), which
// checks only the memory that comes through the heap and counts its own in
// a process's peak.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define SWEPT_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SWEPT_ADDRESS_SANITIZER 1  // clang's way of saying it
#endif
#endif
