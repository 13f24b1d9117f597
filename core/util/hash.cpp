#include "util/hash.h"

#include <cstring>

namespace partscope {

// FNV-1a over 8-byte words (then the tail bytes): 8x fewer multiply steps than byte-wise FNV,
// which took ~40% of Mesh construction at 1M faces in bench_read.
Hasher& Hasher::bytes(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = m_state;
  std::size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h ^= w;
    h *= 1099511628211ull;
    h ^= h >> 29;
  }
  for (; i < size; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  m_state = h;
  return *this;
}

std::uint64_t Hasher::digest() const {
  std::uint64_t z = m_state + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace partscope
