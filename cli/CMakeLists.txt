# cli: the phonoscope command, a thin shell over the pipeline and the libraries: main.cpp
# and one file per subcommand (each registers itself), the shared option parsing, outputs
# and the progress bar. Uses: pipeline, batch, exporters, CLI11.
file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(phonoscope ${_sources})
target_include_directories(phonoscope PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(phonoscope PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json
  phonoscope_pipeline phonoscope_batch phonoscope_exporters)
set_target_properties(phonoscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(phonoscope phonoscope_modules)
