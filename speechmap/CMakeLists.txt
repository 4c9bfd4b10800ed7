# The speech map (SPEC 6): timelines, exposure sheet, per-frame tracks.
# Public header: speechmap/speechmap.h.
file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(phonoscope_speechmap STATIC ${_sources})
target_include_directories(phonoscope_speechmap PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(phonoscope_speechmap PUBLIC nlohmann_json::nlohmann_json)
