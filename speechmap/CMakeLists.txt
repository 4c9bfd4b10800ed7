# speechmap (SPEC 6): tension timelines, the tracks model, phone timings, visemes, phonetic
# keys (with coarticulation), fitted keys, the audio-only jaw, the exposure sheet. Public
# header: speechmap/speechmap.h and the headers it includes. Uses: common, face,
# nlohmann-json.

# The editable phone -> viseme -> tension table, embedded so the binary needs no data path.
set(_visemes "${CMAKE_SOURCE_DIR}/corpora/visemes.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_visemes}")
file(READ "${_visemes}" PHONOSCOPE_VISEMES_JSON)
configure_file(visemes_embedded.h.in
  "${CMAKE_CURRENT_BINARY_DIR}/generated/speechmap/visemes_embedded.h" @ONLY)

phonoscope_library(speechmap)
target_include_directories(phonoscope_speechmap PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(phonoscope_speechmap PUBLIC phonoscope_common phonoscope_face nlohmann_json::nlohmann_json)
