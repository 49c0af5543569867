// FNV-1a, 64 bits: the content keys of eyetooth's caches and stamps (not security). GL-free.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace eyetooth {

// The FNV-1a 64 offset basis.
inline constexpr uint64_t kFnv64Basis = 14695981039346656037ull;
// The basis without its last digit, which the environment cache's and the bakes' keys have
// always used: kept, so that their cache entries and the shipped bake's key stay valid.
inline constexpr uint64_t kFnv64LegacyBasis = 1469598103934665603ull;

// Over n bytes (its own name: a string literal and a basis must not pick it as (data, n)).
inline uint64_t fnv1a64Bytes(const void* data, size_t n, uint64_t h = kFnv64Basis) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}
inline uint64_t fnv1a64(std::string_view s, uint64_t h = kFnv64Basis) { return fnv1a64Bytes(s.data(), s.size(), h); }

// 16 lower-case hex digits.
inline std::string hex16(uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

}  // namespace eyetooth
