# Tests of the procedural head and the posed face mesh: closed seams at several lip
# tessellations, no self-intersection at the mouth, mesh files (with UVs, MTL materials and
# vertex colours; PLY files checked before reading), a second head topology, eyes, lids and
# teeth.
phonoscope_test(face_mesh_tests
  SOURCES mesh_checks.cpp seam_test.cpp parts_test.cpp topology_test.cpp identity_mesh_test.cpp mesh_files_test.cpp
          ply_check_test.cpp
  LIBS phonoscope_face phonoscope_image)
