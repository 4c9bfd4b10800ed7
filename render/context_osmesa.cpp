// OSMesa, the fallback when EGL cannot start: libOSMesa is opened at run time, so a
// machine without it still renders through EGL. OSMesa wants a client buffer to be
// current; a 1x1 one suffices since all drawing goes to framebuffer objects.
#include "render/detail/context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <stdexcept>

namespace phonoscope::render {
namespace {

struct OSMesaLibrary {
  void* handle = nullptr;
  decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
  decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&OSMesaGetCurrentContext) currentContext = nullptr;
  decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
  decltype(&OSMesaDestroyContext) destroyContext = nullptr;
};

// Opened once and kept for the process (its GL entry points must stay valid).
const OSMesaLibrary& library() {
  static const OSMesaLibrary lib = [] {
    OSMesaLibrary l;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"})
      if ((l.handle = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!l.handle) return l;
    l.createContextAttribs = reinterpret_cast<decltype(l.createContextAttribs)>(
        dlsym(l.handle, "OSMesaCreateContextAttribs"));
    l.makeCurrent = reinterpret_cast<decltype(l.makeCurrent)>(dlsym(l.handle, "OSMesaMakeCurrent"));
    l.currentContext =
        reinterpret_cast<decltype(l.currentContext)>(dlsym(l.handle, "OSMesaGetCurrentContext"));
    l.getProcAddress =
        reinterpret_cast<decltype(l.getProcAddress)>(dlsym(l.handle, "OSMesaGetProcAddress"));
    l.destroyContext =
        reinterpret_cast<decltype(l.destroyContext)>(dlsym(l.handle, "OSMesaDestroyContext"));
    return l;
  }();
  return lib;
}

class OSMesaGlContext : public GlContext {
 public:
  OSMesaGlContext() {
    const OSMesaLibrary& lib = library();
    if (!lib.handle) throw std::runtime_error("OSMesa: libOSMesa cannot be loaded");
    if (!lib.createContextAttribs || !lib.makeCurrent || !lib.currentContext ||
        !lib.getProcAddress || !lib.destroyContext)
      throw std::runtime_error("OSMesa: libOSMesa lacks OSMesaCreateContextAttribs");
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                              OSMESA_DEPTH_BITS, 0,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3,
                              0};
    context_ = lib.createContextAttribs(attributes, nullptr);
    if (!context_) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
    makeCurrent();
    finishSetup("OSMesa", [](const char* name) {
      return reinterpret_cast<void*>(library().getProcAddress(name));
    });
  }
  ~OSMesaGlContext() override { library().destroyContext(context_); }
  void makeCurrent() override {
    const OSMesaLibrary& lib = library();
    if (lib.currentContext() == context_) return;
    if (!lib.makeCurrent(context_, pixel_, GL_UNSIGNED_BYTE, 1, 1))
      throw std::runtime_error("OSMesa: cannot make the context current");
  }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char pixel_[4] = {};
};

}  // namespace

std::unique_ptr<GlContext> createOSMesaContext() { return std::make_unique<OSMesaGlContext>(); }

}  // namespace phonoscope::render
