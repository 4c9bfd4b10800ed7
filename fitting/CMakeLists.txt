# The fitting library (SPEC 3, 4): traced mouth keys (the keys file format and its
# importers), tracing keys from video (dlib, OpenCV) and the fit of muscle tensions to
# keys. Public header: fitting/fitting.h. Every fitting/*.cpp belongs to the library.
find_package(dlib REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Ceres REQUIRED)

file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(phonoscope_fitting STATIC ${_sources})
target_include_directories(phonoscope_fitting PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(phonoscope_fitting
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json phonoscope_face
  PRIVATE phonoscope_audio dlib::dlib ${OpenCV_LIBS} Ceres::ceres)
