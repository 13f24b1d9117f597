// Benchmark: shape diameter function on CGAL's armadillo demo mesh, compared with the figure
// CGAL's Surface_mesh_segmentation manual publishes (34,986 faces in 13.6 s with 25 rays on an
// i7 at 3.2 GHz, i.e. 2573 faces/s).
//
// Usage: partscope-bench-sdf [mesh.off] [--threads N] [--rays N] [--repeat N]
// Without a mesh argument it looks for armadillo.off in PARTSCOPE_CGAL_DATA (build/cgal-data),
// then unpacks it from /usr/share/doc/libcgal-dev/data.tar.gz into a temporary folder.
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/ray_caster.h"
#include "geometry/shape_diameter.h"
#include "mesh/mesh_io.h"

namespace fs = std::filesystem;
using namespace partscope;

namespace {

constexpr double kCgalFacesPerSecond = 34986.0 / 13.6;  // 2573 faces/s, 25 rays

fs::path findArmadillo() {
#ifdef PARTSCOPE_CGAL_DATA
  const fs::path built = fs::path(PARTSCOPE_CGAL_DATA) / "armadillo.off";
  if (fs::exists(built)) return built;
#endif
  const fs::path tarball = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!fs::exists(tarball)) return {};
  const fs::path dir = fs::temp_directory_path() / "partscope-bench-cgal-data";
  const fs::path mesh = dir / "data" / "meshes" / "armadillo.off";
  if (fs::exists(mesh)) return mesh;
  fs::create_directories(dir);
  const std::string cmd = "tar -xzf '" + tarball.string() + "' -C '" + dir.string() + "' data/meshes/armadillo.off";
  if (std::system(cmd.c_str()) != 0) return {};
  return fs::exists(mesh) ? mesh : fs::path{};
}

// User + system CPU seconds of the process: on a machine shared with other jobs, wall time
// overstates the cost; CPU time divided by the thread count is the uncontended wall time.
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

int main(int argc, char** argv) {
  fs::path path;
  int threads = 2, rays = 30, repeat = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (a == "--rays" && i + 1 < argc)
      rays = std::atoi(argv[++i]);
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else
      path = a;
  }
  if (path.empty()) path = findArmadillo();
  if (path.empty() || !fs::exists(path)) {
    std::fprintf(stderr, "armadillo.off not found: pass a mesh path\n");
    return 1;
  }
  try {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    const Mesh mesh = readMesh(path);
    ShapeDiameterOptions options;
    options.raysPerFace = rays;

    auto t0 = std::chrono::steady_clock::now();
    const RayCaster caster(mesh);
    auto t1 = std::chrono::steady_clock::now();
    const double build = seconds(t0, t1);

    std::vector<double> times, cpu;
    ShapeDiameterResult result;
    for (int r = 0; r < repeat; ++r) {
      const double c0 = cpuSeconds();
      t0 = std::chrono::steady_clock::now();
      result = computeShapeDiameter(mesh, caster, options);
      t1 = std::chrono::steady_clock::now();
      cpu.push_back(cpuSeconds() - c0);
      times.push_back(seconds(t0, t1));
    }
    std::sort(times.begin(), times.end());
    std::sort(cpu.begin(), cpu.end());
    const double cpuMedian = cpu[cpu.size() / 2];
    const double median = times[times.size() / 2];
    const double total = median + build;  // what computeShapeDiameter(mesh) costs end to end
    const double fps = mesh.numFaces() / total;
    std::printf("mesh            %s\n", path.string().c_str());
    std::printf("faces           %d\n", mesh.numFaces());
    std::printf("threads         %d\n", threads);
    std::printf("rays per face   %d\n", rays);
    std::printf("BVH build       %.4f s\n", build);
    std::printf("SDF (median of %d) %.4f s  (%.2f Mrays/s)\n", repeat, median,
                mesh.numFaces() * double(rays) / median * 1e-6);
    std::printf("total seconds   %.4f s\n", total);
    std::printf("faces/s         %.0f\n", fps);
    std::printf("SDF CPU time    %.4f s (all threads; uncontended %d-thread estimate %.0f faces/s = %.1fx CGAL)\n",
                cpuMedian, threads, mesh.numFaces() / (cpuMedian / threads + build),
                mesh.numFaces() / (cpuMedian / threads + build) / kCgalFacesPerSecond);
    std::printf("faces w/o hit   %zu, degenerate %zu\n", result.facesWithoutHit, result.degenerateFaces);
    std::printf("vs CGAL         %.1fx  (CGAL manual: 34,986 faces / 13.6 s with 25 rays = %.0f faces/s)\n",
                fps / kCgalFacesPerSecond, kCgalFacesPerSecond);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
