find_package(Boost 1.81 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# simavr's pkg-config file requires libelf's, which Debian does not ship; the library itself
# links libelf.so.1 already.
find_path(SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr REQUIRED)
find_library(SIMAVR_LIBRARY simavr REQUIRED)

add_library(armd_sim
    avr_board.cpp
    core_board.cpp
    ir_optics.cpp
    line_faults.cpp
    line_speed.cpp
    pty_port.cpp
    scenario.cpp
    servo_bank.cpp
    sim_host.cpp
    sim_object.cpp
    simulator.cpp
    ssc32u_board.cpp
    tcp_port.cpp
    unit.cpp
    world.cpp)
target_include_directories(armd_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(armd_sim SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIR})
target_link_libraries(armd_sim
    PUBLIC armd_arm armd_sensor armd_fw_core Boost::headers nlohmann_json::nlohmann_json Threads::Threads
    PRIVATE ${SIMAVR_LIBRARY})
armd_warnings(armd_sim)

add_executable(armsim armsim_main.cpp armsim_options.cpp control_channel.cpp)
target_link_libraries(armsim PRIVATE armd_sim armd_resource_path)
armd_warnings(armsim)
target_compile_definitions(armsim PRIVATE ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
