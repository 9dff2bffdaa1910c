// render/offscreen_window.hpp: a render window with no display.
//
// An OSMesa context (core profile 3.2) draws into a buffer the window owns;
// VTK renders through a vtkGenericOpenGLRenderWindow whose context is that
// one (it blits its frame to the current framebuffer, i.e. the buffer).
// read_rgb() reads the buffer directly: no second render, no GPU readback.
// The executable must link bubblebed_glx_shim (see glx_shim.cpp).
//
// A window belongs to the thread that made it: OSMesa contexts are current
// per thread, so create, render and destroy it on one thread.
#pragma once

#include <cstdint>
#include <vector>

#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
struct osmesa_context;

namespace bubblebed::render {

class OffscreenWindow {
 public:
  OffscreenWindow(int width, int height);
  ~OffscreenWindow();
  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  vtkGenericOpenGLRenderWindow* window() { return window_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // Renders every renderer of the window into the buffer.
  void render();
  // The last frame as 8-bit RGB, top row first (3 * width * height bytes).
  void read_rgb(std::vector<std::uint8_t>& rgb) const;

 private:
  void make_current();
  int width_, height_;
  std::vector<std::uint8_t> rgba_;  // OSMesa's colour buffer, bottom row first
  osmesa_context* context_ = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
};

}  // namespace bubblebed::render
