// 64-bit FNV-1a (Fowler, Noll, Vo): a small, stable, non-cryptographic hash of bytes, for names
// and fingerprints that must not change between runs or machines.
#pragma once

#include <cstdint>
#include <string_view>

namespace marionette {

inline constexpr uint64_t kFnv1aOffset = 0xcbf29ce484222325ull;  // the offset basis

// The hash of `bytes`, continuing from `hash` (kFnv1aOffset to start), so a hash of several
// pieces is Fnv1a(b, Fnv1a(a)).
constexpr uint64_t Fnv1a(std::string_view bytes, uint64_t hash = kFnv1aOffset) {
  constexpr uint64_t kPrime = 0x100000001b3ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kPrime;
  }
  return hash;
}

}  // namespace marionette
