# The phonoscope command line: main.cpp plus one cmd_*.cpp file per subcommand, and the
# export formats (one export_*.cpp file per format, mouth_shapes.cpp for Rhubarb shapes).
file(GLOB _commands CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp")
file(GLOB _exporters CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/export_*.cpp")
add_executable(phonoscope main.cpp output.cpp progress.cpp ${_commands} ${_exporters}
  mouth_shapes.cpp)
target_include_directories(phonoscope PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(phonoscope PRIVATE PHONOSCOPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(phonoscope PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json
  phonoscope_face)
foreach(_lib phonoscope_audio phonoscope_fitting phonoscope_speechmap phonoscope_render)
  if(TARGET ${_lib})
    target_link_libraries(phonoscope PRIVATE ${_lib})
  endif()
endforeach()
set_target_properties(phonoscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
