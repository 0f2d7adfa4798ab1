#pragma once
// XXH64 (Yann Collet's xxHash, 64-bit variant, as specified in xxhash's doc/xxhash_spec.md):
// a fast non-cryptographic hash with good avalanche, here for telling studies apart
// (core/workspace/StudyIdentity). Bytes are read as little-endian words, as the spec says; the
// build refuses a big-endian host rather than hash differently there.
#include <cstddef>
#include <cstdint>
#include <string>

namespace cardio {

std::uint64_t xxh64(const void* data, std::size_t bytes, std::uint64_t seed = 0);
inline std::uint64_t xxh64(const std::string& text, std::uint64_t seed = 0) {
  return xxh64(text.data(), text.size(), seed);
}
// 16 lower-case hex digits.
std::string hex64(std::uint64_t value);

}  // namespace cardio
