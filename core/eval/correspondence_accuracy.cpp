// Eq. 3.5 through area tables: sum_{i,j} a_i a_j [ (l_i == l_j) == (t_i == t_j) ] groups the
// faces of each shape by (computed label, truth label); the indicator depends only on the groups.
#include "eval/correspondence_accuracy.h"

#include <map>
#include <string>
#include <utility>

#include "mesh/labels.h"
#include "util/errors.h"

namespace partscope {
namespace {

void check(const Mesh& m, const std::vector<int>& l, const std::vector<int>& t, const char* which) {
  if (static_cast<int>(l.size()) != m.numFaces() || static_cast<int>(t.size()) != m.numFaces())
    throw InvalidInput(std::string("correspondence accuracy: labels of shape ") + which + " do not match its " +
                       std::to_string(m.numFaces()) + " faces");
  if (!(m.totalArea() > 0.0))
    throw InvalidInput(std::string("correspondence accuracy: shape ") + which + " has zero area");
}

std::map<std::pair<int, int>, double> areaTable(const Mesh& m, const std::vector<int>& l, const std::vector<int>& t) {
  std::map<std::pair<int, int>, double> table;
  for (int f = 0; f < m.numFaces(); ++f) table[{l[f], t[f]}] += m.faceAreas()[f];
  return table;
}

}  // namespace

double correspondenceAccuracy(const Mesh& meshA, const std::vector<int>& labelsA, const std::vector<int>& truthA,
                              const Mesh& meshB, const std::vector<int>& labelsB, const std::vector<int>& truthB) {
  check(meshA, labelsA, truthA, "A");
  check(meshB, labelsB, truthB, "B");
  const auto ta = areaTable(meshA, labelsA, truthA), tb = areaTable(meshB, labelsB, truthB);
  double good = 0.0;
  for (const auto& [ka, aa] : ta)
    for (const auto& [kb, ab] : tb)
      if ((ka.first == kb.first) == (ka.second == kb.second)) good += aa * ab;
  return good / (meshA.totalArea() * meshB.totalArea());
}

double correspondenceAccuracyBruteForce(const Mesh& meshA, const std::vector<int>& labelsA,
                                        const std::vector<int>& truthA, const Mesh& meshB,
                                        const std::vector<int>& labelsB, const std::vector<int>& truthB) {
  check(meshA, labelsA, truthA, "A");
  check(meshB, labelsB, truthB, "B");
  double num = 0.0, den = 0.0;
  for (int i = 0; i < meshA.numFaces(); ++i)
    for (int j = 0; j < meshB.numFaces(); ++j) {
      const double w = meshA.faceAreas()[i] * meshB.faceAreas()[j];
      const int dl = labelsA[i] == labelsB[j], dt = truthA[i] == truthB[j];
      num += w * std::abs(dl + dt - 1);  // eq. 3.5 literally
      den += w;
    }
  return num / den;
}

double supervisedLabelingAccuracy(const Mesh& mesh, const std::vector<int>& labels, const std::vector<int>& truth) {
  check(mesh, labels, truth, "");
  double good = 0.0;
  for (int f = 0; f < mesh.numFaces(); ++f)
    if (labels[f] == truth[f] && truth[f] != kUnlabelled) good += mesh.faceAreas()[f];
  return good / mesh.totalArea();
}

}  // namespace partscope
