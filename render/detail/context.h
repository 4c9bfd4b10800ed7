// A headless OpenGL 3.3 core context: EGL on Mesa's surfaceless platform (llvmpipe on a
// machine with no GPU, no display needed), or OSMesa when EGL cannot start. The context
// has no window and no default framebuffer worth drawing to: the renderer draws into its
// own framebuffer objects. Internal to the render library.
#pragma once

#include "render/detail/gl.h"
#include "render/render.h"

#include <memory>
#include <string>

namespace phonoscope::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void makeCurrent() = 0;  // on the calling thread
  const gl::Functions& gl() const { return gl_; }
  // "EGL surfaceless" or "OSMesa", then the GL renderer string.
  const std::string& description() const { return description_; }

 protected:
  void finishSetup(const std::string& backend, gl::ProcLoader loader);  // loads, checks 3.3
  gl::Functions gl_;
  std::string description_;
};

std::unique_ptr<GlContext> createEglContext();     // throws "EGL: problem"
std::unique_ptr<GlContext> createOSMesaContext();  // throws "OSMesa: problem"

// The requested back end; Auto tries EGL, then OSMesa, and reports both failures.
std::unique_ptr<GlContext> createContext(Backend backend);

}  // namespace phonoscope::render
