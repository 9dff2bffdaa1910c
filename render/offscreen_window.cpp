// render/offscreen_window.cpp: OSMesa context + vtkGenericOpenGLRenderWindow.
//
// vtkGenericOpenGLRenderWindow asks its user, through events, whether the
// context is current, supports OpenGL and is direct; the answers here are
// always yes, since the OSMesa context is made current before each render.
// VTK draws into its own framebuffer object and, in BlitToCurrent mode,
// copies the frame to the framebuffer that is bound, which is OSMesa's
// buffer. The OffScreenRendering flag stays off: it would make VTK look for
// an X or EGL off-screen path of its own.
#include "render/offscreen_window.hpp"

#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkGenericOpenGLRenderWindow.h>

namespace bubblebed::render {

namespace {

// WindowIsCurrentEvent passes a bool*; the two others an int*.
void answer_bool_yes(vtkObject*, unsigned long, void*, void* call_data) {
  *static_cast<bool*>(call_data) = true;
}
void answer_int_yes(vtkObject*, unsigned long, void*, void* call_data) {
  *static_cast<int*>(call_data) = 1;
}

void observe(vtkGenericOpenGLRenderWindow* window, unsigned long event,
             void (*answer)(vtkObject*, unsigned long, void*, void*)) {
  vtkNew<vtkCallbackCommand> command;
  command->SetCallback(answer);
  window->AddObserver(event, command);
}

OSMesaContext create_core_context() {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, 24,
                            OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 2,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) throw std::runtime_error("OSMesa: cannot create a core 3.2 context");
  return context;
}

}  // namespace

OffscreenWindow::OffscreenWindow(int width, int height)
    : width_(width), height_(height),
      rgba_(static_cast<std::size_t>(width) * height * 4) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("OffscreenWindow: size must be positive, got " +
                                std::to_string(width) + " x " + std::to_string(height));
  context_ = create_core_context();
  make_current();
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  observe(window_, vtkCommand::WindowIsCurrentEvent, answer_bool_yes);
  observe(window_, vtkCommand::WindowSupportsOpenGLEvent, answer_int_yes);
  observe(window_, vtkCommand::WindowIsDirectEvent, answer_int_yes);
  window_->SetIsCurrent(true);
  window_->SetSupportsOpenGL(1);
  window_->SetIsDirect(1);
  window_->SetFrameBlitModeToBlitToCurrent();
  window_->SetMultiSamples(0);
  window_->SetSize(width, height);
  window_->SetReadyForRendering(true);
}

OffscreenWindow::~OffscreenWindow() {
  // VTK frees its GL objects in this context (no throwing in a destructor).
  OSMesaMakeCurrent(context_, rgba_.data(), GL_UNSIGNED_BYTE, width_, height_);
  window_->Finalize();
  window_ = nullptr;
  OSMesaDestroyContext(context_);
}

void OffscreenWindow::make_current() {
  if (!OSMesaMakeCurrent(context_, rgba_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa: cannot make the context current");
}

void OffscreenWindow::render() {
  if (OSMesaGetCurrentContext() != context_) make_current();
  window_->Render();
  glFinish();
}

void OffscreenWindow::read_rgb(std::vector<std::uint8_t>& rgb) const {
  const std::size_t w = width_, h = height_;
  rgb.resize(3 * w * h);
  // OSMesa stores the bottom row first; PNG wants the top row first.
  for (std::size_t row = 0; row < h; ++row) {
    const std::uint8_t* src = rgba_.data() + 4 * w * (h - 1 - row);
    std::uint8_t* dst = rgb.data() + 3 * w * row;
    for (std::size_t i = 0; i < w; ++i) {
      dst[3 * i + 0] = src[4 * i + 0];
      dst[3 * i + 1] = src[4 * i + 1];
      dst[3 * i + 2] = src[4 * i + 2];
    }
  }
}

}  // namespace bubblebed::render
