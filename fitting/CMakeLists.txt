# fitting (SPEC 4): traced keys carried into model space, and the Ceres fit of the mouth's
# muscle tensions to them. Public headers: fitting/model_space.h, fitting/fit.h; internal:
# fitting/detail/; the module: fitting/module/. Uses: keys, face, Ceres (in the module),
# Eigen, nlohmann-json.
find_package(Ceres REQUIRED)
phonoscope_library(fitting)
target_link_libraries(phonoscope_fitting PUBLIC phonoscope_keys phonoscope_face Eigen3::Eigen
  nlohmann_json::nlohmann_json)
# The Ceres problems, loaded by the commands that fit (fitting/detail/fit_module.h).
phonoscope_module(fitting LIBS phonoscope_fitting Ceres::ceres)
