#include "vtk_viewport.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>
#include <memory>

namespace partscope::widgets {

void VtkViewport::setDefaultSurfaceFormat() {
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  fmt.setRedBufferSize(8);
  fmt.setGreenBufferSize(8);
  fmt.setBlueBufferSize(8);
  fmt.setAlphaBufferSize(8);
  fmt.setDepthBufferSize(8);
  fmt.setStencilBufferSize(0);
  // VTK keeps its own (multisampled when asked) framebuffers; Qt's only receives a blit.
  fmt.setSamples(0);
  QSurfaceFormat::setDefaultFormat(fmt);
}

VtkViewport::VtkViewport(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(64, 64);

  m_window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  m_window->SetReadyForRendering(false);
  m_window->SetFrameBlitModeToNoBlit();
  // VTK defaults to 8x MSAA in its own framebuffers. Under Mesa llvmpipe (CI, remote sessions)
  // that multiplies fill cost; PARTSCOPE_MSAA=n opts in on real GPUs.
  m_window->SetMultiSamples(qEnvironmentVariableIntValue("PARTSCOPE_MSAA"));
  m_windowCallback->SetClientData(this);
  m_windowCallback->SetCallback(&VtkViewport::onWindowEvent);
  for (unsigned long e :
       {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent, vtkCommand::WindowSupportsOpenGLEvent,
        vtkCommand::WindowIsDirectEvent, vtkCommand::WindowFrameEvent, vtkCommand::CursorChangedEvent})
    m_window->AddObserver(e, m_windowCallback);

  m_renderer = vtkSmartPointer<vtkRenderer>::New();
  m_renderer->SetBackground(0.93, 0.94, 0.96);
  m_renderer->SetBackground2(0.70, 0.74, 0.80);
  m_renderer->GradientBackgroundOn();
  m_window->AddRenderer(m_renderer);

  m_interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  m_interactor->SetRenderWindow(m_window);
  m_interactor->EnableRenderOff();  // we render from paintGL only
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  m_interactor->SetInteractorStyle(style);
  m_interactorCallback->SetClientData(this);
  m_interactorCallback->SetCallback(&VtkViewport::onInteractorEvent);
  for (unsigned long e : {vtkCommand::RenderEvent, vtkCommand::CreateTimerEvent, vtkCommand::DestroyTimerEvent})
    m_interactor->AddObserver(e, m_interactorCallback);
  // Camera drags and wheel steps (the style brackets each with Start/EndInteractionEvent).
  for (unsigned long e : {vtkCommand::StartInteractionEvent, vtkCommand::EndInteractionEvent})
    style->AddObserver(e, m_interactorCallback);
  m_interactor->Initialize();

  m_cameraCallback->SetClientData(this);
  m_cameraCallback->SetCallback(&VtkViewport::onCameraModified);
  watchCamera();
}

VtkViewport::~VtkViewport() {
  // Release VTK's GL resources while our context still exists.
  if (m_ready && context()) {
    makeCurrent();
    finalizeVtk();
    doneCurrent();
  }
  // ~QOpenGLWidget destroys the context after this destructor: its aboutToBeDestroyed must not call
  // into the VtkViewport that no longer exists (UBSan's vptr check).
  disconnect(m_contextConnection);
  if (m_watchedCamera) m_watchedCamera->RemoveObserver(m_cameraCallback);
  m_window->RemoveObserver(m_windowCallback);
  m_interactor->RemoveObserver(m_interactorCallback);
}

vtkGenericOpenGLRenderWindow* VtkViewport::renderWindow() const { return m_window; }
vtkGenericRenderWindowInteractor* VtkViewport::interactor() const { return m_interactor; }
vtkRenderer* VtkViewport::renderer() const { return m_renderer; }

void VtkViewport::watchCamera() {
  vtkCamera* cam = m_renderer->GetActiveCamera();
  if (cam == m_watchedCamera) return;
  if (m_watchedCamera) m_watchedCamera->RemoveObserver(m_cameraCallback);
  m_watchedCamera = cam;
  cam->AddObserver(vtkCommand::ModifiedEvent, m_cameraCallback);
}

void VtkViewport::bumpView() {
  ++m_viewGeneration;
  emit viewChanged();
}

void VtkViewport::linkCameras(VtkViewport* a, VtkViewport* b) {
  // The copy modifies the other camera, which emits viewChanged again: the shared flag stops the
  // echo (vtkCamera's setters also ignore unchanged values).
  auto copying = std::make_shared<bool>(false);
  auto follow = [copying](VtkViewport* from, VtkViewport* to) {
    if (*copying) return;
    *copying = true;
    vtkCamera* src = from->renderer()->GetActiveCamera();
    vtkCamera* dst = to->renderer()->GetActiveCamera();
    dst->SetPosition(src->GetPosition());
    dst->SetFocalPoint(src->GetFocalPoint());
    dst->SetViewUp(src->GetViewUp());
    dst->SetViewAngle(src->GetViewAngle());
    dst->SetParallelProjection(src->GetParallelProjection());
    dst->SetParallelScale(src->GetParallelScale());
    to->renderer()->ResetCameraClippingRange();
    to->update();
    *copying = false;
  };
  connect(a, &VtkViewport::viewChanged, b, [a, b, follow] { follow(a, b); });
  connect(b, &VtkViewport::viewChanged, a, [a, b, follow] { follow(b, a); });
}

void VtkViewport::setHomeView(const std::array<double, 3>& direction, const std::array<double, 3>& up) {
  m_homeDirection = direction;
  m_homeUp = up;
}

void VtkViewport::resetView() { lookAlong(m_homeDirection, m_homeUp); }

void VtkViewport::lookAlong(const std::array<double, 3>& direction, const std::array<double, 3>& up) {
  aimCamera(direction, up, nullptr);
}

void VtkViewport::lookAt(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                         const std::array<double, 3>& direction, const std::array<double, 3>& up) {
  double bounds[6] = {lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]};
  aimCamera(direction, up, bounds);
}

void VtkViewport::aimCamera(const std::array<double, 3>& direction, const std::array<double, 3>& up, double* bounds) {
  watchCamera();
  vtkCamera* cam = m_renderer->GetActiveCamera();
  cam->SetPosition(-direction[0], -direction[1], -direction[2]);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(up[0], up[1], up[2]);
  if (bounds)
    m_renderer->ResetCamera(bounds);
  else
    m_renderer->ResetCamera();  // the visible props (and VTK's own check for an empty scene)
  m_renderer->ResetCameraClippingRange();
  update();
}

QPointF VtkViewport::toDisplay(const QPointF& p) const {
  const double r = devicePixelRatioF();
  const double hDevice = std::round(height() * r);
  return {p.x() * r, hDevice - p.y() * r};
}

QImage VtkViewport::screenshot() { return grabFramebuffer(); }

bool VtkViewport::saveScreenshot(const QString& path) {
  const QImage img = screenshot();
  return !img.isNull() && img.save(path, "PNG");
}

void VtkViewport::finalizeVtk() {
  if (!m_ready) return;
  m_window->Finalize();
  m_window->SetReadyForRendering(false);
  m_ready = false;
}

void VtkViewport::initializeGL() {
  m_surface = context()->surface();
  m_window->SetOwnContext(false);
  m_window->SetReadyForRendering(true);
  m_window->OpenGLInitContext();
  if (const auto* r = reinterpret_cast<const char*>(context()->functions()->glGetString(GL_RENDERER))) {
    m_rendererName = QString::fromLatin1(r);
    const QString lower = m_rendererName.toLower();
    m_softwareRenderer = lower.contains("llvmpipe") || lower.contains("softpipe") || lower.contains("swiftshader") ||
                         lower.contains("software");
  }
  m_ready = true;
  disconnect(m_contextConnection);  // a context replaced by a new one (reparenting) says nothing more
  m_contextConnection = connect(
      context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { finalizeVtk(); }, Qt::DirectConnection);
}

void VtkViewport::resizeGL(int w, int h) {
  const double r = devicePixelRatioF();
  const int dw = static_cast<int>(std::round(w * r)), dh = static_cast<int>(std::round(h * r));
  m_interactor->UpdateSize(dw, dh);  // also resizes the render window
  m_window->SetSize(dw, dh);
  m_window->SetDPI(static_cast<int>(72 * r));
  bumpView();
}

void VtkViewport::paintGL() {
  if (!m_ready) return;
  m_inPaint = true;
  vtkOpenGLState* st = m_window->GetState();
  st->Reset();
  st->Push();
  st->vtkglDepthFunc(GL_LEQUAL);  // Qt leaves GL_LESS; VTK expects GL_LEQUAL
  m_window->Render();

  // Rendering may have switched contexts (progress events repainting other widgets).
  makeCurrent();
  const double r = devicePixelRatioF();
  const int dw = static_cast<int>(std::round(width() * r)), dh = static_cast<int>(std::round(height() * r));
  st->PushFramebufferBindings();
  st->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  unsigned int attachment = GL_COLOR_ATTACHMENT0;
  st->vtkglDrawBuffers(1, &attachment);
  st->vtkglDisable(GL_SCISSOR_TEST);
  context()->functions()->glDisable(GL_SCISSOR_TEST);
  int src[2] = {dw, dh};
  if (vtkOpenGLFramebufferObject* fbo = m_window->GetRenderFramebuffer()) fbo->GetLastSize(src);
  m_window->BlitDisplayFramebuffer(0, 0, 0, src[0], src[1], 0, 0, dw, dh, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // VTK's alpha may be < 1 (translucent background); Qt composes the widget with it.
  st->vtkglColorMask(false, false, false, true);
  st->vtkglClearColor(0, 0, 0, 1);
  st->vtkglClear(GL_COLOR_BUFFER_BIT);
  st->vtkglColorMask(true, true, true, true);
  st->PopFramebufferBindings();
  st->Pop();
  m_inPaint = false;
  emit frameRendered();
}

void VtkViewport::onWindowEvent(vtkObject*, unsigned long eventId, void* clientData, void* callData) {
  auto* self = static_cast<VtkViewport*>(clientData);
  switch (eventId) {
    case vtkCommand::WindowMakeCurrentEvent:
      // The context's own makeCurrent: QOpenGLWidget::makeCurrent() would rebind Qt's FBO
      // behind VTK's binding cache (transparent black frames, GL_FRAMEBUFFER_UNSUPPORTED).
      if (self->context() && self->m_surface) self->context()->makeCurrent(self->m_surface);
      break;
    case vtkCommand::WindowIsCurrentEvent: {
      bool& current = *static_cast<bool*>(callData);
      current = self->context() && QOpenGLContext::currentContext() == self->context();
      break;
    }
    case vtkCommand::WindowSupportsOpenGLEvent:
    case vtkCommand::WindowIsDirectEvent:
      *static_cast<int*>(callData) = 1;
      break;
    case vtkCommand::WindowFrameEvent:
      if (!self->m_inPaint) self->update();
      break;
    case vtkCommand::CursorChangedEvent: {
      const int shape = *static_cast<int*>(callData);
      Qt::CursorShape c = Qt::ArrowCursor;
      switch (shape) {
        case VTK_CURSOR_CROSSHAIR:
          c = Qt::CrossCursor;
          break;
        case VTK_CURSOR_SIZEALL:
          c = Qt::SizeAllCursor;
          break;
        case VTK_CURSOR_HAND:
          c = Qt::PointingHandCursor;
          break;
        case VTK_CURSOR_SIZENS:
          c = Qt::SizeVerCursor;
          break;
        case VTK_CURSOR_SIZEWE:
          c = Qt::SizeHorCursor;
          break;
        default:
          break;
      }
      self->setCursor(c);
      break;
    }
    default:
      break;
  }
}

void VtkViewport::onInteractorEvent(vtkObject*, unsigned long eventId, void* clientData, void*) {
  auto* self = static_cast<VtkViewport*>(clientData);
  vtkGenericRenderWindowInteractor* iren = self->m_interactor;
  if (eventId == vtkCommand::RenderEvent) {
    self->update();
  } else if (eventId == vtkCommand::StartInteractionEvent) {
    self->cameraInteractionStarted();
  } else if (eventId == vtkCommand::EndInteractionEvent) {
    self->cameraInteractionEnded();
  } else if (eventId == vtkCommand::CreateTimerEvent) {
    const int platformId = self->m_nextTimerId++;
    const int vtkId = iren->GetTimerEventId();
    auto* timer = new QTimer(self);
    timer->setSingleShot(iren->GetTimerEventType() == vtkRenderWindowInteractor::OneShotTimer);
    timer->setInterval(static_cast<int>(iren->GetTimerEventDuration()));
    connect(timer, &QTimer::timeout, self, [self, vtkId] {
      self->m_interactor->SetTimerEventId(vtkId);
      self->m_interactor->TimerEvent();
    });
    self->m_timers[platformId] = timer;
    iren->SetTimerEventPlatformId(platformId);
    timer->start();
  } else if (eventId == vtkCommand::DestroyTimerEvent) {
    auto it = self->m_timers.find(iren->GetTimerEventPlatformId());
    if (it != self->m_timers.end()) {
      it->second->stop();
      it->second->deleteLater();
      self->m_timers.erase(it);
    }
  }
}

void VtkViewport::onCameraModified(vtkObject*, unsigned long, void* clientData, void*) {
  static_cast<VtkViewport*>(clientData)->bumpView();
}

bool VtkViewport::event(QEvent* e) {
  // Events arrive during construction, before the interactor exists.
  if (!m_interactor) return QOpenGLWidget::event(e);
  const double r = devicePixelRatioF();
  auto setInfo = [&](const QPointF& pos, Qt::KeyboardModifiers mods, bool dbl) {
    m_interactor->SetEventInformationFlipY(
        static_cast<int>(std::round(pos.x() * r)), static_cast<int>(std::round(pos.y() * r)),
        (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0, 0, dbl ? 1 : 0);
    m_interactor->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
  };
  switch (e->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseMove: {
      if (!m_cameraInteraction) break;
      auto* me = static_cast<QMouseEvent*>(e);
      setInfo(me->position(), me->modifiers(), e->type() == QEvent::MouseButtonDblClick);
      unsigned long vtkEvent = vtkCommand::NoEvent;
      const bool press = e->type() != QEvent::MouseButtonRelease;
      if (e->type() == QEvent::MouseMove) {
        vtkEvent = vtkCommand::MouseMoveEvent;
      } else if (me->button() == Qt::LeftButton) {
        vtkEvent = press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
      } else if (me->button() == Qt::MiddleButton) {
        vtkEvent = press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
      } else if (me->button() == Qt::RightButton) {
        vtkEvent = press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
      }
      if (vtkEvent != vtkCommand::NoEvent) m_interactor->InvokeEvent(vtkEvent, me);
      e->accept();
      return true;
    }
    case QEvent::Wheel: {
      if (!m_cameraInteraction) break;
      auto* we = static_cast<QWheelEvent*>(e);
      setInfo(we->position(), we->modifiers(), false);
      m_wheelAccumulator += we->angleDelta().y();
      while (m_wheelAccumulator >= 120) {
        m_interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, we);
        m_wheelAccumulator -= 120;
      }
      while (m_wheelAccumulator <= -120) {
        m_interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, we);
        m_wheelAccumulator += 120;
      }
      e->accept();
      return true;
    }
    case QEvent::Enter:
      m_interactor->InvokeEvent(vtkCommand::EnterEvent, e);
      break;
    case QEvent::Leave:
      m_interactor->InvokeEvent(vtkCommand::LeaveEvent, e);
      break;
    // Keys are not forwarded: vtkInteractorStyle's defaults ('w' wireframe on every actor, 'e'
    // exit, '3' stereo) would fight the application's own shortcuts (1-9 select labels).
    default:
      break;
  }
  return QOpenGLWidget::event(e);
}

}  // namespace partscope::widgets
