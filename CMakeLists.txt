cmake_minimum_required(VERSION 3.25)
project(armd VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ARMD_WERROR "Treat warnings as errors" ON)
option(ARMD_FIRMWARE "Build the AVR firmware (needs gcc-avr)" ON)
option(ARMD_BENCH "Build the benchmark programs" ON)

include(cmake/Warnings.cmake)
include(cmake/Version.cmake)
include(CTest)

find_package(Threads REQUIRED)

# BOOST_ASIO_NO_DEPRECATED changes Asio's signatures (socket::close returns void instead of an
# error_code), and the linker keeps one copy of every inline function: set on one library only,
# it lets another library's copy be called with the wrong calling convention. Every C++
# translation unit sees it.
add_compile_definitions($<$<COMPILE_LANGUAGE:CXX>:BOOST_ASIO_NO_DEPRECATED>)

# One folder per concern; each adds its own targets and tests. The order is the data flow of
# docs/architecture.md: pure arm model first, the api last.
set(ARMD_COMPONENTS
    firmware
    server/common
    server/arm
    server/sensor
    server/device
    server/flash
    server/doctor
    server/motion
    server/store
    server/sorting
    server/calibration
    server/programs
    server/routes
    server/mqtt
    server/fleet
    server/api
    server/app
    sim
    tests
    clients
    bench
    fuzz)
foreach(component IN LISTS ARMD_COMPONENTS)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
        add_subdirectory(${component})
    endif()
endforeach()
