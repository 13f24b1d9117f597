#include "util/sampling.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace partscope {

std::vector<int> sampleIndices(int n, int m, std::mt19937_64& rng) {
  std::vector<int> idx(static_cast<std::size_t>(std::max(0, n)));
  std::iota(idx.begin(), idx.end(), 0);
  m = std::max(0, std::min(m, n));
  for (int i = 0; i < m; ++i) {
    const int j = i + static_cast<int>(rng() % static_cast<std::uint64_t>(n - i));
    std::swap(idx[static_cast<std::size_t>(i)], idx[static_cast<std::size_t>(j)]);
  }
  idx.resize(static_cast<std::size_t>(m));
  std::sort(idx.begin(), idx.end());
  return idx;
}

}  // namespace partscope
