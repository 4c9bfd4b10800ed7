# exporters (SPEC 9): tension tracks to the tools animators use, one Exporter per format
# writing to a stream: JSON, TSV, CSV, Rhubarb TSV/JSON, Moho switch data, binary glTF.
# Public headers: exporters/exporter.h, exporters/mouth_shapes.h; internal:
# exporters/detail/. Uses: speechmap (tracks, visemes), face, common, nlohmann-json.
phonoscope_library(exporters)
target_link_libraries(phonoscope_exporters PUBLIC phonoscope_speechmap PRIVATE phonoscope_face glm::glm
  nlohmann_json::nlohmann_json)
