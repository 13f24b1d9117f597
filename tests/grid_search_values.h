#pragma once
// Every value the two-level grid search of the supervised method can return for one weight
// (core/methods/supervised/supervised.cpp, refine()): a level-1 value g, g / f or g * f around a
// positive one, or 0, s / f^2, s / f around 0 (s = the smallest positive level-1 value). Shared by
// the core and CLI tests of the grid search.
#include <vector>

namespace partscope::test {

inline std::vector<double> gridSearchReachable(const std::vector<double>& grid, double f) {
  std::vector<double> v = grid;
  double smallest = 0;
  for (double g : grid)
    if (g > 0) {
      v.push_back(g / f);
      v.push_back(g * f);
      if (smallest == 0 || g < smallest) smallest = g;
    }
  if (smallest > 0) {
    v.push_back(smallest / (f * f));
    v.push_back(smallest / f);
  }
  return v;
}

}  // namespace partscope::test
