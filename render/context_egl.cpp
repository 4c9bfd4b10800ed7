// EGL on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless): a GL 3.3 core
// context made current with no surface at all (EGL_KHR_surfaceless_context).
#include "render/detail/context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace phonoscope::render {
namespace {

std::string eglProblem(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(eglGetError()));
  return "EGL: " + what + " (error " + code + ")";
}

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + n, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// One display for the process: eglTerminate would end every context on it.
EGLDisplay surfacelessDisplay() {
  static std::mutex mutex;
  static EGLDisplay display = EGL_NO_DISPLAY;
  std::lock_guard<std::mutex> lock(mutex);
  if (display != EGL_NO_DISPLAY) return display;
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
    throw std::runtime_error("EGL: the surfaceless Mesa platform is not available");
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) throw std::runtime_error("EGL: no eglGetPlatformDisplayEXT");
  EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d == EGL_NO_DISPLAY) throw std::runtime_error(eglProblem("no surfaceless display"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(d, &major, &minor)) throw std::runtime_error(eglProblem("cannot initialise"));
  display = d;
  return display;
}

class EglContext : public GlContext {
 public:
  EglContext() {
    display_ = surfacelessDisplay();
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    if (!hasExtension(extensions, "EGL_KHR_surfaceless_context"))
      throw std::runtime_error("EGL: no surfaceless contexts (EGL_KHR_surfaceless_context)");
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(eglProblem("no desktop OpenGL"));
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, configAttributes, &config, 1, &count) || count < 1) {
      if (!hasExtension(extensions, "EGL_KHR_no_config_context"))
        throw std::runtime_error(eglProblem("no OpenGL config"));
      config = nullptr;  // EGL_NO_CONFIG_KHR
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3,
                                        EGL_CONTEXT_MINOR_VERSION, 3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttributes);
    if (context_ == EGL_NO_CONTEXT)
      throw std::runtime_error(eglProblem("cannot create an OpenGL 3.3 core context"));
    makeCurrent();
    finishSetup("EGL surfaceless", [](const char* name) {
      return reinterpret_cast<void*>(eglGetProcAddress(name));
    });
  }
  ~EglContext() override {
    if (eglGetCurrentContext() == context_)
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  void makeCurrent() override {
    if (eglGetCurrentContext() == context_) return;
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw std::runtime_error(eglProblem("cannot make the context current"));
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> createEglContext() { return std::make_unique<EglContext>(); }

}  // namespace phonoscope::render
