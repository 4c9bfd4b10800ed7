# compare (SPEC 7): syncs scored against the actor's traced mouth (errors, r, lag,
# closures, over-articulation), the report, the plot of the openings, the side-by-side
# video. Uses: speechmap, keys, fitting (model space), face, render, audio, common, OpenCV.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
phonoscope_library(compare)
target_link_libraries(phonoscope_compare PUBLIC phonoscope_speechmap phonoscope_keys phonoscope_render
  nlohmann_json::nlohmann_json PRIVATE phonoscope_fitting phonoscope_audio ${OpenCV_LIBS})
target_include_directories(phonoscope_compare SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
