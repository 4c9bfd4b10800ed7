# Tests of the procedural head and the posed face mesh: closed seams at several lip
# tessellations, no self-intersection at the mouth, mesh files, a second head topology,
# eyes, lids and teeth, PLY files checked before reading.
phonoscope_test(face_mesh_tests
  SOURCES mesh_checks.cpp seam_test.cpp parts_test.cpp topology_test.cpp identity_mesh_test.cpp ply_check_test.cpp
  LIBS phonoscope_face)
