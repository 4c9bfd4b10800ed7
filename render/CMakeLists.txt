# render (render/render.h): offscreen OpenGL 3.3 core through EGL's surfaceless Mesa
# platform (OSMesa, opened at run time, as the fallback), PNG stills, captions, clips
# through the ffmpeg program. Internal headers: render/detail/. Uses: face, common, EGL,
# OpenCV.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
phonoscope_library(render)
target_link_libraries(phonoscope_render PUBLIC phonoscope_face phonoscope_common glm::glm
  PRIVATE PkgConfig::EGL ${OpenCV_LIBS} Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(phonoscope_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
