find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

add_library(armd_arm STATIC
    config_loader.cpp
    dh_chain.cpp
    kinematics.cpp
    mass_model.cpp
    inverse_kinematics.cpp
    jacobian.cpp
    paper_torques.cpp
    pose.cpp
    servo_calibration.cpp
    statics.cpp
    supply.cpp
    workspace.cpp)
target_link_libraries(armd_arm PUBLIC armd_common Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
armd_warnings(armd_arm)
