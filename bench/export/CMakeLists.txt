# Export speed: Rhubarb cues and glTF baking per second of dialogue (25 fps tracks).
set(_app ${CMAKE_SOURCE_DIR}/app)
add_executable(bench_export bench_export.cpp ${_app}/export_input.cpp ${_app}/export_gltf.cpp
  ${_app}/export_rhubarb_tsv.cpp ${_app}/mouth_shapes.cpp)
target_compile_definitions(bench_export PRIVATE PHONOSCOPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(bench_export PRIVATE phonoscope_face phonoscope_speechmap
  nlohmann_json::nlohmann_json benchmark::benchmark benchmark::benchmark_main)
