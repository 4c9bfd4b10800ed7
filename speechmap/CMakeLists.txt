# The speech map (SPEC 6): timelines, exposure sheet, per-frame tracks, phoneme timings,
# visemes, PocketSphinx forced alignment. Public header: speechmap/speechmap.h.

find_package(PkgConfig REQUIRED)
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx)
# Debian's pocketsphinx.pc names /usr/include/sphinxbase, which does not exist: keep the
# include folders that do.
set(_sphinx_includes "")
foreach(_dir ${POCKETSPHINX_INCLUDE_DIRS})
  if(EXISTS "${_dir}")
    list(APPEND _sphinx_includes "${_dir}")
  endif()
endforeach()

# The editable phone -> viseme -> tension table, embedded so the binary needs no data path.
set(_visemes "${CMAKE_SOURCE_DIR}/corpora/visemes.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_visemes}")
file(READ "${_visemes}" PHONOSCOPE_VISEMES_JSON)
configure_file(visemes_embedded.h.in
  "${CMAKE_CURRENT_BINARY_DIR}/generated/speechmap/visemes_embedded.h" @ONLY)

file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(phonoscope_speechmap STATIC ${_sources})
target_include_directories(phonoscope_speechmap PUBLIC ${CMAKE_SOURCE_DIR}
  PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated" ${_sphinx_includes})
target_link_libraries(phonoscope_speechmap PUBLIC phonoscope_face nlohmann_json::nlohmann_json
  PRIVATE ${POCKETSPHINX_LINK_LIBRARIES})
