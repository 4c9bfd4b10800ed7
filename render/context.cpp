#include "render/detail/context.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

namespace phonoscope::render {

namespace {

// llvmpipe deals each frame's 64-pixel tiles out to its threads, one per core unless
// LP_NUM_THREADS says otherwise. A talking face redraws a few dozen tiles of very unequal
// cost, and with one thread per core one core idles while the other finishes the last
// tiles; twice as many threads as cores keep both busy (front 640x480 4x MSAA on 2 cores:
// 133 -> 152 fps). Set when the library loads, before any thread or context; a value the
// user set is kept.
const bool kRasterizerThreads = [] {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return setenv("LP_NUM_THREADS", std::to_string(std::min(2 * cores, 16u)).c_str(), 0) == 0;
}();

}  // namespace

namespace gl {
Functions load(ProcLoader loader) {
  Functions f;
#define PHONOSCOPE_GL_LOAD(type, name)                                             \
  f.name = reinterpret_cast<PFNGL##type##PROC>(loader("gl" #name));                \
  if (!f.name) throw std::runtime_error("OpenGL function gl" #name " is missing");
  PHONOSCOPE_GL_FUNCTIONS(PHONOSCOPE_GL_LOAD)
#undef PHONOSCOPE_GL_LOAD
  return f;
}
}  // namespace gl

void GlContext::finishSetup(const std::string& backend, gl::ProcLoader loader) {
  gl_ = gl::load(loader);
  GLint major = 0, minor = 0;
  gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33)
    throw std::runtime_error(backend + ": OpenGL " + std::to_string(major) + "." +
                             std::to_string(minor) + " context, 3.3 needed");
  const char* renderer = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
  description_ = backend + ", " + (renderer ? renderer : "unknown renderer") + ", OpenGL " +
                 std::to_string(major) + "." + std::to_string(minor) + " core";
}

std::unique_ptr<GlContext> createContext(Backend backend) {
  if (backend == Backend::Egl) return createEglContext();
  if (backend == Backend::OSMesa) return createOSMesaContext();
  std::string eglProblem;
  try {
    return createEglContext();
  } catch (const std::exception& e) {
    eglProblem = e.what();
  }
  try {
    return createOSMesaContext();
  } catch (const std::exception& e) {
    throw std::runtime_error("no OpenGL 3.3 context: " + eglProblem + "; " + e.what());
  }
}

}  // namespace phonoscope::render
