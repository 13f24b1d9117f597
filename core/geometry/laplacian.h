#pragma once
// The cotangent Laplace-Beltrami operator of a triangle mesh, built from intrinsically mollified edge lengths
// [Sharp & Crane 2020, sec. 4.5] so that near-degenerate and degenerate triangles cannot produce infinite or
// negative cotangents, with the lumped (barycentric) mass matrix. Shared by the heat method (geodesics.h) and the
// Laplace-Beltrami eigenbasis (functional_map.h).
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct CotanLaplacian {
  Eigen::SparseMatrix<double> stiffness;         // L: positive semi-definite, zero row sums
  Eigen::VectorXd mass;                          // lumped mass: a third of each incident face's intrinsic area;
                                                 // vertices of no face get h^2 (their rows of L are zero)
  Eigen::Matrix<double, Eigen::Dynamic, 3> cot;  // mollified cotangent of the angle at corner k of face f
  Eigen::VectorXd intrinsicAreas;                // per face, from the mollified lengths (Heron)
  double meanEdgeLength = 0.0;                   // h, before mollification
};

// Pre: mesh with at least one face; mollifyFactor >= 0 (delta = mollifyFactor * h). Throws InvalidInput (no
// faces, every edge of zero length, bad factor; messages start with `what`), Cancelled.
// Threading: pure function of the mesh.
CotanLaplacian mollifiedCotanLaplacian(const Mesh& mesh, double mollifyFactor, const char* what,
                                       const RunControl& control = {});

}  // namespace partscope
