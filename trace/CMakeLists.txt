# trace (SPEC 3, thesis 5.6.3): video of the actor to mouth keys: dlib's face detector and
# 68-point shape predictor, tracking, temporal stabilising, the choice of key frames at the
# sound's accents, the review contact sheet. Public header: trace/trace.h. Uses: keys,
# audio (the video's accents), image (video frames, the sheet), common; in the module
# (trace/module/): dlib, OpenCV's core and imgproc (the tracker's grey frames and crops),
# and the landmark model's cache (trace/module/landmark_model.h).
find_package(dlib REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
phonoscope_library(trace)
target_link_libraries(phonoscope_trace PUBLIC phonoscope_keys PRIVATE phonoscope_audio phonoscope_image)
# dlib and OpenCV, loaded by the commands that trace (trace/detail/tracker_module.h).
phonoscope_module(trace LIBS phonoscope_trace phonoscope_image dlib::dlib opencv_core opencv_imgproc)
