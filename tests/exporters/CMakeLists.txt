# Export tests: every format read back by an independent reader (Python's json and csv,
# a Rhubarb/Moho re-import and a GLB reader in tests/exporters/*.py, and the Khronos glTF
# validator from npm, installed into this build folder by the test itself).
find_program(PHONOSCOPE_PYTHON3 NAMES python3)
find_program(PHONOSCOPE_NODE NAMES node nodejs)
find_program(PHONOSCOPE_NPM NAMES npm)

# The Rhubarb shape classifier and the tracks reader, as plain functions.
phonoscope_test(test_mouth_shapes
  SOURCES test_mouth_shapes.cpp
  LIBS phonoscope_exporters phonoscope_face nlohmann_json::nlohmann_json)

# ARKit weights and Oculus visemes solved from the model, and the solver beneath.
phonoscope_test(test_blendshapes
  SOURCES test_blendshapes.cpp
  LIBS phonoscope_exporters phonoscope_face phonoscope_speechmap)

# `phonoscope export` run as a program, its outputs read back by the readers (and TinyGLTF,
# which also writes the textured head).
find_package(TinyGLTF REQUIRED)
phonoscope_test(test_export_cli
  SOURCES test_export_cli.cpp ${CMAKE_SOURCE_DIR}/tests/character/test_head.cpp
  LIBS phonoscope_face phonoscope_speechmap nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
target_include_directories(test_export_cli PRIVATE ${CMAKE_SOURCE_DIR}/tests/character)
add_dependencies(test_export_cli phonoscope)
target_compile_definitions(test_export_cli PRIVATE
  PHONOSCOPE_PYTHON3="${PHONOSCOPE_PYTHON3}"
  PHONOSCOPE_NODE="${PHONOSCOPE_NODE}"
  PHONOSCOPE_NPM="${PHONOSCOPE_NPM}"
  PHONOSCOPE_EXPORT_TOOLS="${CMAKE_CURRENT_BINARY_DIR}/tools"
  PHONOSCOPE_EXPORT_TESTS="${CMAKE_CURRENT_SOURCE_DIR}")
