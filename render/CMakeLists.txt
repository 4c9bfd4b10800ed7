# The render library (render/render.h): offscreen OpenGL 3.3 core through EGL's
# surfaceless Mesa platform (OSMesa, opened at run time, as the fallback), PNG stills,
# clips through the ffmpeg program, tension-track reading.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(phonoscope_render STATIC ${_sources})
target_include_directories(phonoscope_render PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(phonoscope_render PUBLIC phonoscope_face glm::glm
  PRIVATE PkgConfig::EGL ${OpenCV_LIBS} nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(phonoscope_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
