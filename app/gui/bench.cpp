#include "bench.h"

#include <sys/resource.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "label_document.h"
#include "mesh/mesh_io.h"
#include "mesh_view.h"
#include "tool_controller.h"

namespace partscope::app {
namespace {

// One step of midpoint subdivision (each triangle -> 4). Benchmark input only.
Mesh subdivide(const Mesh& m) {
  std::map<std::pair<int, int>, int> mid;
  std::vector<Eigen::Vector3d> V;
  for (int v = 0; v < m.numVertices(); ++v) V.push_back(m.vertex(v));
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto [it, inserted] = mid.emplace(key, static_cast<int>(V.size()));
    if (inserted) V.push_back((V[a] + V[b]) / 2.0);
    return it->second;
  };
  Mesh::Faces F(4 * m.numFaces(), 3);
  for (int f = 0; f < m.numFaces(); ++f) {
    const int a = m.faces()(f, 0), b = m.faces()(f, 1), c = m.faces()(f, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    F.row(4 * f) << a, ab, ca;
    F.row(4 * f + 1) << b, bc, ab;
    F.row(4 * f + 2) << c, ca, bc;
    F.row(4 * f + 3) << ab, bc, ca;
  }
  Mesh::Vertices Vm(static_cast<Eigen::Index>(V.size()), 3);
  for (std::size_t i = 0; i < V.size(); ++i) Vm.row(static_cast<Eigen::Index>(i)) = V[i].transpose();
  return Mesh(std::move(Vm), std::move(F), {}, m.name());
}

// The subdivision level whose face count is closest to `faces` (in ratio).
Mesh subdivideTo(Mesh m, int faces) {
  while (std::abs(std::log(4.0 * m.numFaces() / faces)) < std::abs(std::log(1.0 * m.numFaces() / faces)))
    m = subdivide(m);
  return m;
}

// Process CPU time (all threads, including Mesa's llvmpipe rasteriser threads), ms.
double cpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void settle() {
  for (int i = 0; i < 5; ++i) QApplication::processEvents();
}

}  // namespace

int runGuiBench(const QString& meshPath, int largeFaces, int brushFaces) {
  Mesh base;
  try {
    base = readMesh(std::filesystem::path(meshPath.toStdU16String()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "partscope --bench: %s\n", e.what());
    return 1;
  }
  std::printf("input %s: %d faces; load average at start: %s", qPrintable(meshPath), base.numFaces(), [] {
    static char buf[128] = "?\n";
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
      if (!std::fgets(buf, sizeof buf, f)) buf[0] = 0;
      std::fclose(f);
    }
    return buf;
  }());
  widgets::MeshView view;
  view.resize(1280, 800);
  view.show();
  settle();
  view.makeCurrent();
  const auto* renderer = reinterpret_cast<const char*>(view.context()->functions()->glGetString(GL_RENDERER));
  std::printf("viewport %dx%d device pixels (dpr %.2f), OpenGL renderer: %s\n", view.deviceWidth(), view.deviceHeight(),
              view.dpr(), renderer ? renderer : "?");
  view.doneCurrent();

  // --- fixed cost of a frame: one small triangle (clear, compose into the widget, swap) ---
  {
    Mesh::Vertices V(3, 3);
    V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    Mesh::Faces F(1, 3);
    F << 0, 1, 2;
    view.setMesh(std::make_shared<const Mesh>(V, F));
    view.repaint();
    settle();
    std::vector<double> empty;
    QElapsedTimer t;
    for (int i = 0; i < 20; ++i) {
      t.restart();
      view.repaint();
      QApplication::processEvents();
      empty.push_back(t.nsecsElapsed() / 1e6);
    }
    std::printf("\n[fixed cost] frame with one triangle (clear + compose + swap, no mesh work): median %.2f ms\n",
                median(empty));
  }

  // --- brush and fill at ~100K faces ---
  {
    auto mesh = std::make_shared<const Mesh>(subdivideTo(base, brushFaces));
    LabelDocument doc;
    doc.reset(mesh, Labeling::unlabelled(mesh->numFaces()));
    doc.addLabel("a");
    doc.addLabel("b");
    QObject::connect(&doc, &LabelDocument::facesChanged, &view, [&](const std::vector<int>& faces) {
      view.updateFaceLabels(faces, doc.faceLabels(), doc.labeling().colours);
    });
    view.setMesh(mesh);
    view.setLabels(doc.faceLabels(), doc.labeling().colours);
    view.repaint();
    settle();
    ToolController tools(&view, &doc);
    tools.setBrushRadius(20);
    std::printf("\n[brush/fill] mesh %d faces\n", mesh->numFaces());
    QElapsedTimer t;
    t.start();
    view.pickFace(QPointF(view.width() / 2.0, view.height() / 2.0));
    std::printf("  first ID pass (hardware selector capture): %.1f ms\n", t.nsecsElapsed() / 1e6);
    std::vector<double> pickMs, relabelMs, redrawMs, totalMs, cpuTotal;
    int painted = 0;
    doc.beginStroke();
    for (int i = 0; i < 60; ++i) {
      const QPointF p(view.width() * (0.3 + 0.4 * i / 59.0), view.height() * (0.45 + 0.1 * std::sin(i * 0.3)));
      const double cpu0 = cpuMs();
      t.restart();
      ScreenRegion disk;
      disk.centre = {p.x() * view.dpr(), p.y() * view.dpr()};
      disk.radius = 20 * view.dpr();
      const auto faces = view.visibleFacesInRegion(disk);
      const double a = t.nsecsElapsed() / 1e6;
      painted += doc.paintFaces(faces, i % 2);
      const double b = t.nsecsElapsed() / 1e6;
      view.repaint();
      QApplication::processEvents();
      const double c = t.nsecsElapsed() / 1e6;
      pickMs.push_back(a);
      relabelMs.push_back(b - a);
      redrawMs.push_back(c - b);
      totalMs.push_back(c);
      cpuTotal.push_back(cpuMs() - cpu0);
    }
    doc.endStroke();
    std::printf(
        "  brush update, radius 20 px, 60 moves, %d face changes: median %.2f ms "
        "(pick %.2f + relabel %.2f + redraw %.2f), max %.2f ms; ID passes %d\n",
        painted, median(totalMs), median(pickMs), median(relabelMs), median(redrawMs),
        *std::max_element(totalMs.begin(), totalMs.end()), view.idPassCount());
    std::printf("  brush update CPU time (process, all threads): median %.2f ms\n", median(cpuTotal));
    {
      std::vector<double> still, stillCpu;
      for (int i = 0; i < 20; ++i) {
        const double cpu0 = cpuMs();
        t.restart();
        view.repaint();
        QApplication::processEvents();
        still.push_back(t.nsecsElapsed() / 1e6);
        stillCpu.push_back(cpuMs() - cpu0);
      }
      std::printf("  redraw without changes (raster only): median %.2f ms wall, %.2f ms CPU\n", median(still),
                  median(stillCpu));
    }
    std::vector<double> fillMs;
    int filled = 0;
    for (int i = 0; i < 5; ++i) {
      const QPointF p(view.width() / 2.0, view.height() / 2.0);
      const int face = view.pickFace(p);
      t.restart();
      AngleFillOptions o;
      const auto region = face >= 0 ? angleBoundedFill(*mesh, face, doc.faceLabels(), o) : std::vector<int>{};
      fillMs.push_back(t.nsecsElapsed() / 1e6);
      filled = static_cast<int>(region.size());
      doc.paintFaces(region, i % 2);
    }
    std::printf("  angle-bounded fill (30 deg): %d faces in median %.2f ms (core only)\n", filled, median(fillMs));
  }

  // --- open-to-first-frame and orbit at ~largeFaces ---
  {
    QElapsedTimer t;
    t.start();
    const Mesh big = subdivideTo(base, largeFaces);
    std::printf("\n[large] subdivided to %d faces in %.0f ms\n", big.numFaces(), t.nsecsElapsed() / 1e6);
    QTemporaryDir dir;
    const QString path = dir.path() + "/large.off";
    writeMesh(std::filesystem::path(path.toStdString()), big);
    LabelDocument doc;
    t.restart();
    doc.openMesh(path);
    const double readMs = t.nsecsElapsed() / 1e6;
    view.setMesh(doc.mesh());
    view.setLabels(doc.faceLabels(), doc.labeling().colours);
    const double buildMs = t.nsecsElapsed() / 1e6;
    view.repaint();
    QApplication::processEvents();
    const double frameMs = t.nsecsElapsed() / 1e6;
    std::printf("  open-to-first-frame: %.0f ms (read OFF %.0f + build VTK arrays %.0f + first frame %.0f)\n", frameMs,
                readMs, buildMs - readMs, frameMs - buildMs);
    // Orbit: the camera turns 3 degrees per frame, as a drag does.
    auto orbitFrames = [&](int frames, std::vector<double>& wall, std::vector<double>& cpu) {
      wall.clear();
      cpu.clear();
      for (int i = 0; i < frames; ++i) {
        const double cpu0 = cpuMs();
        t.restart();
        view.renderer()->GetActiveCamera()->Azimuth(3.0);
        view.repaint();
        QApplication::processEvents();
        wall.push_back(t.nsecsElapsed() / 1e6);
        cpu.push_back(cpuMs() - cpu0);
      }
    };
    std::vector<double> orbit, orbitCpu;
    orbitFrames(30, orbit, orbitCpu);
    std::printf("  orbit frame time, full mesh (30 frames, 3 deg each): median %.1f ms, max %.1f ms\n", median(orbit),
                *std::max_element(orbit.begin(), orbit.end()));
    std::printf("  orbit frame CPU time, full mesh (process, all threads): median %.1f ms\n", median(orbitCpu));
    if (view.lodFaceCount() > 0) {
      // What a mouse drag draws: the interaction proxy (MeshView::setLodFaces).
      std::printf("  interaction proxy: %d faces, built in %.0f ms (inside 'build VTK arrays' above)\n",
                  view.lodFaceCount(), view.lodBuildMs());
      view.setInteracting(true);
      orbitFrames(30, orbit, orbitCpu);
      view.setInteracting(false, true);
      std::printf("  orbit frame time while dragging (proxy, labels): median %.1f ms, max %.1f ms, CPU %.1f ms\n",
                  median(orbit), *std::max_element(orbit.begin(), orbit.end()), median(orbitCpu));
    }
    {
      // The same orbit without per-face colours (uniform shading): isolates the cell-colour cost.
      view.setColourMode(widgets::MeshView::ColourMode::Shading);
      view.repaint();
      std::vector<double> plain, plainCpu;
      orbitFrames(10, plain, plainCpu);
      std::printf("  orbit frame, full mesh, uniform shading (no cell colours): median %.1f ms wall, %.1f ms CPU\n",
                  median(plain), median(plainCpu));
      view.setColourMode(widgets::MeshView::ColourMode::Labels);
    }
    t.restart();
    view.pickFace(QPointF(view.width() / 2.0, view.height() / 2.0));
    std::printf("  ID pass after orbit: %.0f ms\n", t.nsecsElapsed() / 1e6);
    t.restart();
    const int face = view.pickFace(QPointF(view.width() / 2.0, view.height() / 2.0));
    std::printf("  cached pick: %.3f ms\n", t.nsecsElapsed() / 1e6);
    if (face >= 0) {
      t.restart();
      doc.mesh()->adjacency();  // the GUI's open job builds this on a worker; timed apart here
      std::printf("  face adjacency (once per mesh, on the open job's worker): %.0f ms\n", t.nsecsElapsed() / 1e6);
      t.restart();
      const auto region = angleBoundedFill(*doc.mesh(), face, doc.faceLabels());
      std::printf("  angle-bounded fill at %d faces: %zu faces in %.1f ms\n", big.numFaces(), region.size(),
                  t.nsecsElapsed() / 1e6);
    }
  }
  return 0;
}

}  // namespace partscope::app
