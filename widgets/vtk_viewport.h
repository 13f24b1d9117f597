#pragma once
// VtkViewport: a QOpenGLWidget that drives a vtkGenericOpenGLRenderWindow and a
// vtkGenericRenderWindowInteractor, the technique of VTK's own QVTKOpenGLNativeWidget without its
// Qt5-built module (see docs/../shared/notes/qt6-vtk-embedding.md). VTK renders into its own
// framebuffers; paintGL blits them into Qt's. All VTK coordinates are device pixels.
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <QImage>
#include <QOpenGLWidget>
#include <QPointF>
#include <QString>
#include <array>
#include <cstdint>
#include <map>

class QTimer;
class QSurface;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkObject;
class vtkCallbackCommand;

namespace partscope::widgets {

class VtkViewport : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkViewport(QWidget* parent = nullptr);
  ~VtkViewport() override;

  // Sets the default QSurfaceFormat VTK needs (OpenGL 3.2 core, RGBA8, depth, no multisampling).
  // Call before constructing QApplication.
  static void setDefaultSurfaceFormat();

  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;
  vtkRenderer* renderer() const;

  // Camera to fit the visible props, looking along the home direction (default: down -z with +y
  // up); resets the clipping range.
  void resetView();
  // Camera to fit the visible props, looking along direction with view up up (unit, perpendicular),
  // e.g. the six sides of View > Look from (core/geometry/view_direction.h). The home view is kept.
  void lookAlong(const std::array<double, 3>& direction, const std::array<double, 3>& up);
  // The same, fitted to the box [lo, hi] instead of the visible props (a close view of some faces:
  // core facesView); the clipping range still covers every visible prop.
  void lookAt(const std::array<double, 3>& lo, const std::array<double, 3>& hi, const std::array<double, 3>& direction,
              const std::array<double, 3>& up);
  // The direction resetView looks along and its view up (unit, perpendicular; not applied until
  // the next resetView).
  void setHomeView(const std::array<double, 3>& direction, const std::array<double, 3>& up);
  const std::array<double, 3>& homeDirection() const { return m_homeDirection; }
  // The last frame as an image of device-pixel size (renders if needed). GUI thread only.
  QImage screenshot();
  // Writes screenshot() as PNG. Returns false when the file cannot be written.
  bool saveScreenshot(const QString& path);

  // Forward mouse/wheel/key events to VTK's interactor (camera trackball). Tools that use the
  // mouse turn this off (or filter events) so a brush stroke does not rotate the view.
  void setCameraInteraction(bool enabled) { m_cameraInteraction = enabled; }
  bool cameraInteraction() const { return m_cameraInteraction; }

  double dpr() const { return devicePixelRatioF(); }
  // Widget (logical, y down) -> VTK display coordinates (device pixels, y up, continuous: the
  // pixel containing the point is (floor(x), floor(y))).
  QPointF toDisplay(const QPointF& widgetPos) const;
  // Increments whenever the active camera changes or the viewport is resized.
  std::uint64_t viewGeneration() const { return m_viewGeneration; }
  // Whether initializeGL ran (a context exists and VTK is set up).
  bool isReady() const { return m_ready; }
  // GL_RENDERER of the context, and whether it is a CPU rasteriser (Mesa llvmpipe/softpipe,
  // SwiftShader): views then trade detail for frame rate while the camera moves.
  const QString& rendererName() const { return m_rendererName; }
  bool softwareRenderer() const { return m_softwareRenderer; }

  // Requests a repaint (VTK render + blit on the next paintGL).
  void render() { update(); }

  // Keeps the cameras of a and b equal from now on: moving either moves the other (for two views
  // of one mesh side by side). Each keeps its own aspect and clipping range. The link ends when
  // either is destroyed. GUI thread only.
  static void linkCameras(VtkViewport* a, VtkViewport* b);

 signals:
  void viewChanged();  // camera moved or viewport resized (picking caches are stale)
  void frameRendered();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  bool event(QEvent* event) override;
  // Called when a camera drag or wheel step begins / ends (VTK's interactor style events).
  virtual void cameraInteractionStarted() {}
  virtual void cameraInteractionEnded() {}

 private:
  static void onWindowEvent(vtkObject* caller, unsigned long eventId, void* clientData, void* callData);
  static void onInteractorEvent(vtkObject* caller, unsigned long eventId, void* clientData, void* callData);
  static void onCameraModified(vtkObject* caller, unsigned long eventId, void* clientData, void* callData);
  // lookAlong / lookAt: the camera along direction with view up, fitted to bounds (xmin, xmax, ymin, ...)
  // or, when null, to the visible props.
  void aimCamera(const std::array<double, 3>& direction, const std::array<double, 3>& up, double* bounds);
  void watchCamera();
  void finalizeVtk();
  void bumpView();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> m_window;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> m_interactor;
  vtkSmartPointer<vtkRenderer> m_renderer;
  vtkNew<vtkCallbackCommand> m_windowCallback;
  vtkNew<vtkCallbackCommand> m_interactorCallback;
  vtkNew<vtkCallbackCommand> m_cameraCallback;
  vtkObject* m_watchedCamera = nullptr;
  std::map<int, QTimer*> m_timers;  // platform timer id -> timer
  int m_nextTimerId = 1;
  bool m_ready = false;
  bool m_softwareRenderer = false;
  QString m_rendererName;
  bool m_inPaint = false;
  bool m_cameraInteraction = true;
  double m_wheelAccumulator = 0.0;
  std::uint64_t m_viewGeneration = 0;
  std::array<double, 3> m_homeDirection{0.0, 0.0, -1.0};
  std::array<double, 3> m_homeUp{0.0, 1.0, 0.0};
  QSurface* m_surface = nullptr;
  QMetaObject::Connection m_contextConnection;  // context aboutToBeDestroyed -> finalizeVtk
};

}  // namespace partscope::widgets
