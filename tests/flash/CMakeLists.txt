# Flashing: the image and port checks alone, then real avrdude against the Arduino bootloader in
# simavr behind a pty (docs/commissioning.md). Needs the firmware, avrdude and arduino-core-avr:
# required, never skipped, when the firmware is built.
if(DEFINED ARMFW_HEX)
    find_program(ARMD_AVRDUDE avrdude REQUIRED)
    find_file(ARMD_ARDUINO_BOOTLOADER ATmegaBOOT_168_atmega328.hex REQUIRED NO_DEFAULT_PATH
              PATHS /usr/share/arduino/hardware/arduino/avr/bootloaders/atmega)

    add_executable(armd_flash_tests firmware_image_test.cpp serial_port_access_test.cpp avrdude_failure_test.cpp)
    target_link_libraries(armd_flash_tests PRIVATE armd_flash GTest::gtest_main)
    target_compile_definitions(armd_flash_tests PRIVATE ARMFW_HEX="${ARMFW_HEX}")
    add_dependencies(armd_flash_tests armfw)
    armd_warnings(armd_flash_tests)
    gtest_discover_tests(armd_flash_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS flash)

    # Serial: the bootloader's time-out is counted in cycles, and avrdude's in wall time.
    add_executable(armd_flash_sim_tests flash_sim_test.cpp)
    target_link_libraries(armd_flash_sim_tests PRIVATE armd_flash armd_sim GTest::gtest_main)
    target_compile_definitions(armd_flash_sim_tests PRIVATE
        ARMD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config" ARMFW_HEX="${ARMFW_HEX}" ARMFW_ELF="${ARMFW_ELF}"
        ARDUINO_BOOTLOADER_HEX="${ARMD_ARDUINO_BOOTLOADER}")
    add_dependencies(armd_flash_sim_tests armfw)
    armd_warnings(armd_flash_sim_tests)
    armd_discover_simavr_tests(armd_flash_sim_tests "flash;sim")
endif()
