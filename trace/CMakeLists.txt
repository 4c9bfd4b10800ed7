# trace (SPEC 3, thesis 5.6.3): video of the actor to mouth keys: dlib's face detector and
# 68-point shape predictor, tracking, temporal stabilising, the choice of key frames at the
# sound's accents, the review contact sheet. Public header: trace/trace.h. Uses: keys,
# audio (the video's accents), common, dlib, OpenCV.
find_package(dlib REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
phonoscope_library(trace)
target_link_libraries(phonoscope_trace PUBLIC phonoscope_keys PRIVATE phonoscope_audio dlib::dlib ${OpenCV_LIBS})
