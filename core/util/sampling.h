#pragma once
// Drawing random subsets, shared by the methods that sample faces (feature pairing, functional maps).
#include <random>
#include <vector>

namespace partscope {

// Uniform sample of min(m, n) distinct indices of [0, n) (a partial Fisher-Yates shuffle), sorted; deterministic
// for rng, which it advances. Pre: n >= 0, m >= 0. Threading: pure apart from rng.
std::vector<int> sampleIndices(int n, int m, std::mt19937_64& rng);

}  // namespace partscope
