// Benchmark: PartScope's mesh readers against OpenMesh's own reader on a >= 1M-face mesh.
//
// Builds the test mesh by midpoint subdivision (each triangle -> 4) of a real mesh until it has
// at least 1M faces, writes it as binary PLY, OFF, OBJ and binary STL into a temporary folder,
// then reports the best of 3 runs (process CPU ms and wall-clock ms) for
//   ours      readMesh(path): file read + parse + Mesh (areas, normals, bounds, content hash)
//   parse     parseMeshBuffer on the bytes already in memory (the parser alone)
//   OpenMesh  OpenMesh::IO::read_mesh into a default TriMesh (file read + parse + half-edges)
// Usage: partscope-bench-read [mesh file]   (default: CGAL's bunny00.off, else a labeledDb mesh)
//
// OpenMesh's reader header must come before any mesh type is declared.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "bench_support.h"
#include "mesh/mesh.h"
#include "mesh/mesh_io.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace fs = std::filesystem;
using namespace partscope;

namespace {

double cpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// Best of 3 runs: wall-clock ms and process CPU ms (the machine may be shared; CPU time is the
// steadier figure when other jobs compete for the cores).
struct Timing {
  double wall = 1e300, cpu = 1e300;
};
Timing bestOf3(const std::function<void()>& fn) {
  Timing best;
  for (int i = 0; i < 3; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuMs();
    fn();
    const double c1 = cpuMs();
    const auto t1 = std::chrono::steady_clock::now();
    best.wall = std::min(best.wall, std::chrono::duration<double, std::milli>(t1 - t0).count());
    best.cpu = std::min(best.cpu, c1 - c0);
  }
  return best;
}

fs::path defaultInput() {
  const fs::path cgal = fs::path(PARTSCOPE_CGAL_DATA) / "bunny00.off";
  if (fs::exists(cgal)) return cgal;
  const fs::path db = fs::path(PARTSCOPE_SHARED_DATA) / "labeledDb" / "Human" / "1.off";
  if (fs::exists(db)) return db;
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const fs::path input = argc > 1 ? fs::path(argv[1]) : defaultInput();
    if (input.empty()) {
      std::fprintf(stderr, "no input mesh: pass one, or unpack the CGAL demo data / shared data\n");
      return 1;
    }
    Mesh mesh = readMesh(input);
    const int original = mesh.numFaces();
    int levels = 0;
    while (mesh.numFaces() < 1000000) {
      mesh = bench::subdivideMidpoints(mesh);
      ++levels;
    }
    std::printf("input %s (%d faces), %d midpoint subdivision(s): %d vertices, %d faces\n", input.string().c_str(),
                original, levels, mesh.numVertices(), mesh.numFaces());

    const fs::path dir = fs::temp_directory_path() / ("partscope-bench-read-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir);
    struct Case {
      const char* label;
      fs::path path;
      MeshFormat format;
    };
    std::vector<Case> cases = {{"PLY binary", dir / "mesh.ply", MeshFormat::Ply},
                               {"OFF", dir / "mesh.off", MeshFormat::Off},
                               {"OBJ", dir / "mesh.obj", MeshFormat::Obj},
                               {"STL binary", dir / "mesh.stl", MeshFormat::Stl}};
    for (const Case& c : cases) {
      MeshWriteOptions o;
      o.binary = true;
      writeMesh(c.path, mesh, o);
    }

    std::printf("\n%-11s %9s %8s %16s %16s %16s %7s\n", "format", "faces", "file MB", "ours ms cpu/wall",
                "parse ms cpu/wall", "OpenMesh cpu/wall", "ratio");
    for (const Case& c : cases) {
      int ourFaces = 0;
      const Timing ours = bestOf3([&] { ourFaces = readMesh(c.path).numFaces(); });
      const std::string bytes = readFileToString(c.path);
      const Timing parse = bestOf3([&] { (void)parseMeshBuffer(bytes, c.format, c.path.string()); });
      std::size_t omFaces = 0;
      const Timing om = bestOf3([&] {
        OpenMesh::TriMesh_ArrayKernelT<> tm;
        if (!OpenMesh::IO::read_mesh(tm, c.path.string())) throw IoError(c.path.string(), "OpenMesh could not read it");
        omFaces = tm.n_faces();
      });
      std::printf("%-11s %9d %8.1f %7.0f / %6.0f %7.0f / %6.0f %7.0f / %6.0f %7.2f%s\n", c.label, ourFaces,
                  static_cast<double>(fs::file_size(c.path)) / 1e6, ours.cpu, ours.wall, parse.cpu, parse.wall, om.cpu,
                  om.wall, ours.cpu / om.cpu,
                  omFaces == static_cast<std::size_t>(ourFaces) ? "" : "  (OpenMesh face count differs)");
    }
    // Where readMesh spends its time (one run each, CPU ms), for the PLY file.
    {
      const Case& c = cases[0];
      const double t0 = cpuMs();
      const std::string bytes = readFileToString(c.path);
      const double t1 = cpuMs();
      const PolygonSoup soup = parseMeshBuffer(bytes, c.format, c.path.string());
      const double t2 = cpuMs();
      const Mesh m = Mesh::fromPolygons(soup, "x");
      const double t3 = cpuMs();
      std::printf("\nreadMesh breakdown (%s, CPU ms): read file %.0f, parse %.0f, Mesh::fromPolygons %.0f (faces %d)\n",
                  c.label, t1 - t0, t2 - t1, t3 - t2, m.numFaces());
    }
    std::printf("\nratio = ours / OpenMesh CPU time (< 1: ours faster); best of 3 runs each\n");
    fs::remove_all(dir);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
