# The face model (SPEC 2): mesh, rig, muscles, jaw, Bezier-patch lips, teeth, eyes,
# mouth measurements. No rendering and no video I/O here. Internal headers: face/detail/.
# Uses: common (the rig file's reading), image (texture files' checks), Eigen, glm,
# nlohmann-json, OpenMesh, TinyGLTF, tinyobjloader. OpenMesh is private to mesh.cpp (PLY
# I/O), TinyGLTF to detail/gltf_mesh.cpp (reading glTF heads), tinyobjloader to
# detail/obj_mesh.cpp (reading OBJ heads and their MTL).
find_package(OpenMesh REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp")
add_library(phonoscope_face STATIC ${_sources})
target_include_directories(phonoscope_face PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(phonoscope_face PUBLIC phonoscope_common Eigen3::Eigen glm::glm nlohmann_json::nlohmann_json
  PRIVATE OpenMeshCore TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader phonoscope_image)
# OpenMesh's property containers trip GCC's false -Wmaybe-uninitialized inside its headers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(mesh.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
