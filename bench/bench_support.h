#pragma once
// Shared by the benchmarks: the midpoint subdivision that turns a real mesh into a larger one with
// the same shape (partscope-bench-read, -labeling, -cleanup).
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mesh/mesh.h"

namespace partscope::bench {

// Midpoint subdivision: each edge gets one new vertex, each triangle becomes 4 (face order:
// the 4 children of face i are faces 4i..4i+3).
inline Mesh subdivideMidpoints(const Mesh& m) {
  const auto& V = m.vertices();
  const auto& F = m.faces();
  std::unordered_map<std::uint64_t, int> mid;
  mid.reserve(static_cast<std::size_t>(m.numFaces()) * 2);
  std::vector<double> pos(V.data(), V.data() + V.size());
  auto midpoint = [&](int a, int b) {
    const std::uint64_t key =
        (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
    const auto [it, added] = mid.try_emplace(key, static_cast<int>(pos.size() / 3));
    if (added)
      for (int k = 0; k < 3; ++k) pos.push_back(0.5 * (V(a, k) + V(b, k)));
    return it->second;
  };
  Mesh::Faces G(m.numFaces() * 4, 3);
  for (int f = 0; f < m.numFaces(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    G.row(4 * f + 0) << a, ab, ca;
    G.row(4 * f + 1) << ab, b, bc;
    G.row(4 * f + 2) << ca, bc, c;
    G.row(4 * f + 3) << ab, bc, ca;
  }
  Mesh::Vertices W(static_cast<Eigen::Index>(pos.size() / 3), 3);
  std::copy(pos.begin(), pos.end(), W.data());
  return Mesh(std::move(W), std::move(G), {}, m.name());
}

}  // namespace partscope::bench
