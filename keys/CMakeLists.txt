# keys (SPEC 3): traced mouth keys, the keys file format (JSON, CSV) and the importers of
# the layouts users have (dlib 68, Brooke & Summerfield, bare measures). Public header:
# keys/keys.h. Uses: common, Eigen, nlohmann-json.
phonoscope_library(keys)
target_link_libraries(phonoscope_keys PUBLIC phonoscope_common Eigen3::Eigen nlohmann_json::nlohmann_json)
