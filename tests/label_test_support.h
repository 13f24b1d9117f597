#pragma once
// Shared by the tests of label comparison (CLI `compare`, the app's Compare with labels): a copy of
// a two-label ground truth as another method would write it, with the areas a comparison must report;
// and by the tests of removing small pieces (core, CLI): where single-face specks can go; and by the core tests
// that run over the CGAL demo meshes: each readable mesh of a folder, and parts of it by nearest seeded centroid.
#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "mesh/mesh_io.h"
#include "util/errors.h"

#include "mesh/labels.h"
#include "mesh/mesh.h"

namespace partscope::test {

struct RelabelledCopy {
  Labeling labels;            // names "c0", "c1"; ids swapped against the truth
  std::vector<int> moved;     // faces given the other part, ascending
  double movedArea = 0.0;     // their area
  double labelledArea = 0.0;  // area the truth labels
};

// Pre: truth has exactly two labels. move(face, facesMovedSoFar) says whether a labelled face goes
// to the other part.
template <typename Move>
RelabelledCopy swappedCopyWithMovedFaces(const Mesh& mesh, const Labeling& truth, Move move) {
  RelabelledCopy c;
  c.labels = Labeling::unlabelled(mesh.numFaces());
  c.labels.labelId("c0");
  c.labels.labelId("c1");
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const int t = truth.faceLabels[static_cast<std::size_t>(f)];
    if (t < 0) continue;
    c.labelledArea += mesh.faceAreas()[f];
    const bool other = move(f, c.moved.size());
    c.labels.faceLabels[static_cast<std::size_t>(f)] = other ? t : 1 - t;  // after the swap, t is the other part
    if (other) {
      c.movedArea += mesh.faceAreas()[f];
      c.moved.push_back(f);
    }
  }
  return c;
}

// Faces deep inside their parts, where a single-face speck of another label is a piece of its own that
// must go back to its part: labelled faces with three neighbours of their own label, none of them a
// chosen face or next to one; every step-th face in order, at most count of them.
inline std::vector<int> speckSites(const Mesh& mesh, const std::vector<int>& labels, int count, int step) {
  const FaceAdjacency& adj = mesh.adjacency();
  std::vector<char> near(static_cast<std::size_t>(mesh.numFaces()), 0);  // a chosen face or next to one
  std::vector<int> sites;
  for (int f = 0; f < mesh.numFaces() && static_cast<int>(sites.size()) < count; f += step) {
    const int l = labels[static_cast<std::size_t>(f)];
    bool inside = l >= 0 && adj.degree(f) == 3 && !near[f];
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k)
      inside = inside && labels[adj.neighbours[k]] == l && !near[adj.neighbours[k]];
    if (!inside) continue;
    sites.push_back(f);
    near[f] = 1;
    for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k) near[adj.neighbours[k]] = 1;
  }
  return sites;
}

// Calls fn(name, mesh) for each file of dir (sorted by name) that reads as a mesh with 1 to maxFaces faces; the
// others are left out (test_datasets checks what the readers reject). Returns how many meshes fn saw.
template <typename Fn>
int forEachReadableMesh(const std::filesystem::path& dir, int maxFaces, Fn fn) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  int seen = 0;
  for (const auto& path : files) {
    Mesh mesh;
    try {
      mesh = readMesh(path);
    } catch (const Error&) {
      continue;
    }
    if (mesh.numFaces() == 0 || mesh.numFaces() > maxFaces) continue;
    fn(path.filename().string(), mesh);
    ++seen;
  }
  return seen;
}

// Each face the part (0 .. parts - 1) of the nearest of `parts` face centroids drawn from rng (uniformly over the
// faces, in order): a labelling with straight boundaries on any mesh. Pre: mesh has faces.
template <typename Rng>
std::vector<int> nearestCentroidParts(const Mesh& mesh, int parts, Rng& rng) {
  const int F = mesh.numFaces();
  std::uniform_int_distribution<int> anyFace(0, F - 1);
  std::vector<int> centres;
  for (int l = 0; l < parts; ++l) centres.push_back(anyFace(rng));
  std::vector<int> labels(static_cast<std::size_t>(F));
  for (int f = 0; f < F; ++f) {
    double best = std::numeric_limits<double>::infinity();
    for (int l = 0; l < parts; ++l) {
      const double d = (mesh.faceCentroids().row(f) - mesh.faceCentroids().row(centres[l])).squaredNorm();
      if (d < best) {
        best = d;
        labels[static_cast<std::size_t>(f)] = l;
      }
    }
  }
  return labels;
}

}  // namespace partscope::test
