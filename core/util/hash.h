#pragma once
// 64-bit content hashing (FNV-1a over bytes, combined with a splitmix finaliser) for descriptor
// caches keyed by mesh content + options. Not cryptographic.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace partscope {

class Hasher {
 public:
  Hasher& bytes(const void* data, std::size_t size);
  Hasher& text(std::string_view s) { return bytes(s.data(), s.size()); }
  template <class T>
  Hasher& value(const T& v) {
    return bytes(&v, sizeof(T));
  }
  std::uint64_t digest() const;

 private:
  std::uint64_t m_state = 1469598103934665603ull;
};

}  // namespace partscope
