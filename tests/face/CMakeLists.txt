find_package(Ceres REQUIRED)
phonoscope_test(face_tests
  SOURCES muscles_test.cpp mouth_model_test.cpp rig_test.cpp identity_test.cpp skin_tint_test.cpp
  LIBS phonoscope_face Ceres::ceres)
