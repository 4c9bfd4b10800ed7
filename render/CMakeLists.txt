# render (render/render.h): offscreen OpenGL 3.3 core through EGL's surfaceless Mesa
# platform (OSMesa, opened at run time, as the fallback), PNG stills, captioned clips
# through the ffmpeg program. Internal headers: render/detail/. Uses: face, image, common,
# EGL (OSMesa by dlopen).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
phonoscope_library(render)
target_link_libraries(phonoscope_render PUBLIC phonoscope_face phonoscope_image phonoscope_common glm::glm
  PRIVATE PkgConfig::EGL Threads::Threads ${CMAKE_DL_LIBS})
