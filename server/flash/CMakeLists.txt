find_package(Boost 1.81 CONFIG REQUIRED)

# Flashing the board's firmware through its bootloader with avrdude, and checking it afterwards.
add_library(armd_flash
    avrdude.cpp
    board_check.cpp
    firmware_service.cpp
    firmware_flash.cpp
    firmware_image.cpp
    serial_port_access.cpp)
target_link_libraries(armd_flash PUBLIC armd_common armd_device Boost::headers PRIVATE armd_log)
armd_warnings(armd_flash)
