# Rigging any head (issue 13): a head that is not the default one (the procedural head at
# another density and shape, in centimetres and moved, with no teeth or mouth cavity) is
# rigged from its own front render and speaks; bad meshes are refused.
phonoscope_test(character_tests
  SOURCES character_test.cpp test_head.cpp ${CMAKE_SOURCE_DIR}/tests/cli/program.cpp
  LIBS phonoscope_pipeline phonoscope_face phonoscope_render phonoscope_image phonoscope_common
       nlohmann_json::nlohmann_json)
target_include_directories(character_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(character_tests phonoscope)
