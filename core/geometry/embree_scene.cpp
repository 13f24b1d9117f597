#include "geometry/embree_scene.h"

#include <string>
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define PARTSCOPE_HAVE_MXCSR 1
#endif

#include "util/errors.h"

namespace partscope::embree {

namespace {

void checkDevice(RTCDevice device, const char* what) {
  const RTCError err = rtcGetDeviceError(device);
  if (err != RTC_ERROR_NONE)
    throw SolverError(std::string("Embree: ") + what + " failed (error " + std::to_string(static_cast<int>(err)) + ")");
}

}  // namespace

RTCDevice sharedDevice() {
  static RTCDevice device = rtcNewDevice(nullptr);
  if (!device) throw SolverError("Embree: rtcNewDevice failed (CPU without SSE2?)");
  return device;
}

TriangleScene::TriangleScene(const Mesh& mesh, RTCSceneFlags flags) {
  RTCDevice device = sharedDevice();
  m_scene = rtcNewScene(device);
  if (!m_scene) checkDevice(device, "rtcNewScene");
  rtcSetSceneFlags(m_scene, flags);
  rtcSetSceneBuildQuality(m_scene, RTC_BUILD_QUALITY_HIGH);
  const int faces = mesh.numFaces();
  if (faces > 0) {
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    const auto nv = static_cast<std::size_t>(mesh.numVertices());
    // rtcSetNewGeometryBuffer pads and aligns the buffer as Embree's SIMD loads require.
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                              3 * sizeof(unsigned), static_cast<std::size_t>(faces)));
    if (!vb || !ib) {
      rtcReleaseGeometry(geom);
      rtcReleaseScene(m_scene);
      m_scene = nullptr;
      checkDevice(device, "rtcSetNewGeometryBuffer");
      throw SolverError("Embree: could not allocate geometry buffers");
    }
    const auto& V = mesh.vertices();
    for (std::size_t v = 0; v < nv; ++v)
      for (int k = 0; k < 3; ++k) vb[3 * v + k] = static_cast<float>(V(static_cast<Eigen::Index>(v), k));
    const auto& F = mesh.faces();
    for (int f = 0; f < faces; ++f)
      for (int k = 0; k < 3; ++k) ib[3 * f + k] = static_cast<unsigned>(F(f, k));
    rtcCommitGeometry(geom);
    rtcAttachGeometry(m_scene, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(m_scene);
  const RTCError err = rtcGetDeviceError(device);
  if (err != RTC_ERROR_NONE) {
    rtcReleaseScene(m_scene);
    m_scene = nullptr;
    throw SolverError("Embree: scene build failed (error " + std::to_string(static_cast<int>(err)) + ")");
  }
}

TriangleScene::~TriangleScene() {
  if (m_scene) rtcReleaseScene(m_scene);
}

#ifdef PARTSCOPE_HAVE_MXCSR
DenormalsOff::DenormalsOff() : m_saved(_mm_getcsr()) { _mm_setcsr(m_saved | 0x8040u); }  // FTZ (bit 15) | DAZ (bit 6)
DenormalsOff::~DenormalsOff() { _mm_setcsr(m_saved); }
#else
DenormalsOff::DenormalsOff() = default;
DenormalsOff::~DenormalsOff() = default;
#endif

}  // namespace partscope::embree
