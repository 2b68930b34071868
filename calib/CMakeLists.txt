# Calibration: identification models and Jacobians, Ceres problems, design of
# experiments, circle point method, eccentricities. Populated by the
# calibration issues; the target exists now so the runner links one layout.
add_library(testbed_calib INTERFACE)
target_link_libraries(testbed_calib INTERFACE testbed_models Ceres::ceres)
