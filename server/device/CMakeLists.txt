find_package(Boost 1.81 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)

# The wire codec alone: pure, shared with the simulator and its tests.
add_library(armd_device_codec
    crc16.cpp
    device_messages.cpp
    line_framing.cpp
    move_command.cpp)
target_link_libraries(armd_device_codec PUBLIC armd_common)
armd_warnings(armd_device_codec)

add_library(armd_device
    board_core.cpp
    board_settings.cpp
    board_url.cpp
    command_error.cpp
    device.cpp
    device_state.cpp
    firmware_connection.cpp
    firmware_handshake.cpp
    firmware_io.cpp
    firmware_requests.cpp
    ir_ring.cpp
    pty_transport.cpp
    serial_ports.cpp
    serial_transport.cpp
    ssc32u_line.cpp
    ssc32u_link.cpp
    ssc32u_motion.cpp
    state_publisher.cpp
    tcp_transport.cpp
    transport.cpp)
target_link_libraries(armd_device
    PUBLIC armd_device_codec armd_arm armd_sensor armd_fw_core Boost::headers Threads::Threads
    PRIVATE PkgConfig::LIBSERIALPORT)
armd_warnings(armd_device)
