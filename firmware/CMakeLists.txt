# The portable core as a host library (unit tests, the simulator), and the AVR image built from
# the same sources by avr-gcc through src/armfw.c, the unity file the Arduino IDE also compiles.

set(ARMD_FW_CORE_SOURCES
    core/crc16.c
    core/dollar.c
    core/fw_core.c
    core/group.c
    core/line.c
    core/motion.c
    core/out.c
    core/report.c
    core/scan.c
    core/settings.c)

add_library(armd_fw_core STATIC ${ARMD_FW_CORE_SOURCES})
target_include_directories(armd_fw_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core)
set_target_properties(armd_fw_core PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                                              C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
armd_warnings(armd_fw_core)

if(NOT ARMD_FIRMWARE)
    return()
endif()

find_program(AVR_GCC avr-gcc)
find_program(AVR_OBJCOPY avr-objcopy)
find_program(AVR_SIZE avr-size)
if(NOT AVR_GCC OR NOT AVR_OBJCOPY OR NOT AVR_SIZE)
    message(FATAL_ERROR "ARMD_FIRMWARE is ON but avr-gcc/avr-objcopy/avr-size were not found: "
                        "apt-get install gcc-avr binutils-avr avr-libc, or configure with "
                        "-DARMD_FIRMWARE=OFF")
endif()

set(ARMFW_MCU atmega328p)
set(ARMFW_F_CPU 16000000UL)
set(ARMFW_ELF ${CMAKE_CURRENT_BINARY_DIR}/armfw.elf)
set(ARMFW_HEX ${CMAKE_CURRENT_BINARY_DIR}/armfw.hex)
file(GLOB ARMFW_DEPENDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*
                                          ${CMAKE_CURRENT_SOURCE_DIR}/avr/*)
set(ARMFW_FLAGS -mmcu=${ARMFW_MCU} -DF_CPU=${ARMFW_F_CPU} -std=gnu11 -Os -g
                -Wall -Wextra -Werror -ffunction-sections -fdata-sections -Wl,--gc-sections)

add_custom_command(
    OUTPUT ${ARMFW_ELF}
    COMMAND ${AVR_GCC} ${ARMFW_FLAGS} -o ${ARMFW_ELF} ${CMAKE_CURRENT_SOURCE_DIR}/src/armfw.c
    COMMAND ${AVR_SIZE} --format=avr --mcu=${ARMFW_MCU} ${ARMFW_ELF}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/armfw.c ${ARMFW_DEPENDS}
    COMMENT "avr-gcc armfw.elf"
    VERBATIM)
add_custom_command(
    OUTPUT ${ARMFW_HEX}
    COMMAND ${AVR_OBJCOPY} -O ihex -j .text -j .data ${ARMFW_ELF} ${ARMFW_HEX}
    DEPENDS ${ARMFW_ELF}
    COMMENT "avr-objcopy armfw.hex"
    VERBATIM)
add_custom_target(armfw ALL DEPENDS ${ARMFW_ELF} ${ARMFW_HEX})
set(ARMFW_ELF ${ARMFW_ELF} PARENT_SCOPE)
set(ARMFW_HEX ${ARMFW_HEX} PARENT_SCOPE)
