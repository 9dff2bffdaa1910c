// render/glx_shim.cpp: lets Debian's GLX-built VTK run on OSMesa.
//
// VTK's GLEW (libGLEW, built for GLX) loads every OpenGL entry point
// through glXGetProcAddressARB and checks the GLX extensions in glxewInit,
// which fails with no X display. An executable that renders exports these
// two symbols (ENABLE_EXPORTS), which then take precedence over libGL's:
// entry points come from OSMesa and the GLX check is skipped. This file is
// an OBJECT library (bubblebed_glx_shim) so that it is always linked in; in
// a static library nothing references it and the linker would drop it
// (the frames then come out black).
#include <GL/osmesa.h>

extern "C" {

using GlxProc = void (*)();

__attribute__((visibility("default"))) GlxProc glXGetProcAddressARB(const unsigned char* name) {
  return OSMesaGetProcAddress(reinterpret_cast<const char*>(name));
}

__attribute__((visibility("default"))) int glxewInit() { return 0; }

}  // extern "C"
