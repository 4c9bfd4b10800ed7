# The phonoscope command line: main.cpp plus one cmd_*.cpp file per subcommand, the export
# formats (one export_*.cpp file per format, mouth_shapes.cpp for Rhubarb shapes) and the
# batch driver (batch*.cpp), the side-by-side comparison video and the demo's dialogue.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
file(GLOB _commands CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp")
file(GLOB _exporters CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/export_*.cpp")
file(GLOB _batch CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/batch*.cpp")
add_executable(phonoscope main.cpp output.cpp progress.cpp mouth_shapes.cpp side_by_side.cpp
  demo_dialogue.cpp
  ${_commands} ${_exporters} ${_batch})
target_include_directories(phonoscope PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(phonoscope PRIVATE PHONOSCOPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(phonoscope PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json
  phonoscope_face phonoscope_audio phonoscope_fitting phonoscope_speechmap phonoscope_render
  opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
set_target_properties(phonoscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
