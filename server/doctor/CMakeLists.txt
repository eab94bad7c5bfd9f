find_package(Boost 1.81 CONFIG REQUIRED)

# armd doctor: the board's checks before a sort (docs/commissioning.md).
add_library(armd_doctor board_checks.cpp)
target_link_libraries(armd_doctor PUBLIC armd_device armd_flash armd_calibration armd_time_text Boost::headers)
armd_warnings(armd_doctor)
