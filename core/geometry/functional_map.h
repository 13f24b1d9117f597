#pragma once
// Functional maps between shapes [Ovsjanikov et al. 2012] refined by ZoomOut [Melzi et al. 2019].
//
// A shape is described by the first k eigenpairs of its Laplace-Beltrami operator (the mollified cotangent
// Laplacian with the lumped mass, laplacian.h, on the shape scaled to unit area), probe functions that do not
// depend on the pose (the wave kernel signature [Aubry, Schlickewei and Cremers 2011]) and a set of sample points
// (any rows of the basis: vertices, or faces as the mean of their corners). A map from shape i to shape j is a
// k x k matrix C carrying coefficients in i's basis to coefficients in j's; the point map it induces sends each
// sample of j to the sample of i nearest in the mapped basis (rows of Phi_i C^T against rows of Phi_j).
//
// Used by the co-segmentation's candidate FMA (core/methods/coseg, docs/RESULTS.md "Functional maps in the segment
// affinity"), with the values of the diagnostic that preceded it (docs/results_coseg/fmap_explore.py).
#include <Eigen/Core>
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct LaplaceBasisOptions {
  int numEigenpairs = 60;       // k; >= 2 and < the number of vertices used by faces
  double mollifyFactor = 1e-5;  // intrinsic mollification, as the heat method's; >= 0
  double shift = -1e-4;         // shift-invert point sigma (unit-area units; below 0 so L - sigma M is definite)
};

struct LaplaceBasis {
  Eigen::VectorXd eigenvalues;   // k, ascending, >= 0 (clamped), of the shape scaled to unit area
  Eigen::MatrixXd eigenvectors;  // vertices x k, orthonormal in the mass of the unit-area shape; rows of
                                 // vertices of no face are zero
  Eigen::VectorXd mass;          // lumped mass of the unit-area shape per vertex (0 for vertices of no face)
};

// Pre: a mesh with faces of positive total area. Vertices of no face are left out of the eigenproblem (a
// zero-mass vertex would give a spurious zero eigenvalue). Several connected components give one zero eigenvalue
// each. An eigenvalue repeated exactly (a mesh with exact symmetries) may come with fewer copies than its
// multiplicity, as with any Lanczos solver; real scans and models do not have such ties. Throws InvalidInput (no
// surface, too few vertices for k, bad options), SolverError (the eigensolver did not converge), Cancelled. Threading:
// pure; single-threaded.
LaplaceBasis laplaceBasis(const Mesh& mesh, const LaplaceBasisOptions& options = {}, const RunControl& control = {});

// Wave kernel signature per vertex at numEnergies log-energies spread evenly between the logs of the first
// non-zero and the last eigenvalue (eigenvalues below 1e-8 are taken as 1e-8), Gaussian width widthFactor times
// the energy step; each energy's column is scaled to unit Euclidean norm. Pre: k >= 2, numEnergies >= 2,
// widthFactor > 0. Throws InvalidInput. Threading: pure.
Eigen::MatrixXd waveKernelSignature(const LaplaceBasis& basis, int numEnergies = 100, double widthFactor = 7.0);

// What a map needs of one shape.
struct SpectralShape {
  Eigen::VectorXd eigenvalues;   // k
  Eigen::MatrixXd probes;        // k x q: the probe functions' coefficients, Phi^T M D
  Eigen::MatrixXd points;        // samples x k: the basis at the sample points
  Eigen::VectorXd pointWeights;  // samples: the area each sample stands for, summing to 1 (as the unit-area shape)
};

// The area share of each of the given faces among them (their weights as samples of the unit-area shape). Pre: face
// ids valid, some area. Throws InvalidInput.
Eigen::VectorXd sampleFaceWeights(const Mesh& mesh, const std::vector<int>& sampleFaces);

// Faces spread evenly over a mesh, with the area each stands for. Farthest-point sampling on the face centroids
// (Euclidean, so several components are covered like one): the first face is the one whose centroid is farthest
// from the area-weighted centroid of the mesh, each next one the face farthest from those chosen; ties to the lower
// face id. weights[r]: the area share of the faces whose centroid is nearest to faces[r]'s (its Voronoi cell among
// the samples; ties to the earlier sample), summing to 1. min(count, numFaces) faces, sorted by id; all faces, each
// with its own area share, when count >= numFaces and the centroids are distinct. Deterministic (no seed). Cost:
// O(count x numFaces). Pre: count >= 1, a mesh with faces of positive total area. Throws InvalidInput. Threading:
// pure.
struct FaceSample {
  std::vector<int> faces;
  Eigen::VectorXd weights;
};
FaceSample evenFaceSample(const Mesh& mesh, int count);

// The basis and the wave kernel signature of a mesh, sampled at the given faces (each face: the mean of its three
// corners' rows; its weight its area share among the samples). Pre: face ids valid. Throws InvalidInput.
SpectralShape spectralShapeAtFaces(const Mesh& mesh, const LaplaceBasis& basis, const Eigen::MatrixXd& probes,
                                   const std::vector<int>& sampleFaces);
// The same with the samples' weights given (weights[r] for sampleFaces[r]; >= 0, a positive sum; scaled to sum 1).
SpectralShape spectralShapeAtFaces(const Mesh& mesh, const LaplaceBasis& basis, const Eigen::MatrixXd& probes,
                                   const std::vector<int>& sampleFaces, const Eigen::VectorXd& weights);

struct FunctionalMapOptions {
  int initialSize = 20;               // k of the least-squares fit; >= 1
  int finalSize = 60;                 // k after ZoomOut; >= initialSize and <= both bases' sizes
  int step = 5;                       // ZoomOut's increment; >= 1
  double commutativityWeight = 1e-3;  // weight of ||C Lambda_i - Lambda_j C||^2; >= 0
};

struct FunctionalMapResult {
  Eigen::MatrixXd C;                // finalSize x finalSize, from the source's basis to the target's
  std::vector<int> targetToSource;  // per target sample: the source sample it maps to
  double coverage = 0.0;            // share of the source samples' weight that is some target sample's image
};

// The map from `source` to `target`: the least squares C A_source ~ A_target with Laplacian commutativity at
// initialSize, row by row in closed form, then ZoomOut to finalSize (point map at the current size, then C as
// the projection Phi_target^T W Phi_source[point map] at the next). Nearest neighbours by brute force (ties:
// the lower index). Pre: with ZoomOut (finalSize > initialSize), at least finalSize target samples, so that the
// sampled basis has a pseudo-inverse. Throws InvalidInput (sizes). Threading: pure.
FunctionalMapResult functionalMap(const SpectralShape& source, const SpectralShape& target,
                                  const FunctionalMapOptions& options = {});

}  // namespace partscope
