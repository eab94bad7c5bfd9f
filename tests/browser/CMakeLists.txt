# The operator page in Chromium against a real `armd serve --sim` (see docs/web.md). Registered
# only when the armd program is part of the build; then node and the page's npm packages are
# required, never skipped.
# -DARMD_BROWSER_TESTS=OFF leaves them out, for a machine without Chromium.
option(ARMD_BROWSER_TESTS "Run the Playwright tests of the page in headless Chromium" ON)
if(TARGET armd AND ARMD_BROWSER_TESTS)
    find_program(ARMD_NODE node REQUIRED)
    find_program(ARMD_NPM npm REQUIRED)
    set(ARMD_WEB_DIR ${CMAKE_SOURCE_DIR}/web)
    set(ARMD_BROWSER_ARTIFACTS ${CMAKE_BINARY_DIR}/artifacts/browser)

    # The page must be built from the current sources before the browser opens it.
    add_test(NAME browser.build-web COMMAND ${ARMD_NPM} run build WORKING_DIRECTORY ${ARMD_WEB_DIR})
    set_tests_properties(browser.build-web PROPERTIES LABELS browser FIXTURES_SETUP armd_web TIMEOUT 180)

    # The page's pure modules (the event log's wording, the contract's reports) run in Node alone.
    add_test(NAME browser.event-text
             COMMAND ${ARMD_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/event-text.test.mjs)
    set_tests_properties(browser.event-text PROPERTIES LABELS browser TIMEOUT 60)

    add_test(NAME browser.page
             COMMAND ${ARMD_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/page.test.mjs)
    set_tests_properties(browser.page PROPERTIES
        LABELS browser
        RUN_SERIAL TRUE
        FIXTURES_REQUIRED armd_web
        TIMEOUT 480
        ENVIRONMENT "ARMD_BIN=$<TARGET_FILE:armd>;ARMD_WEB_ROOT=${ARMD_WEB_DIR}/dist;ARMD_ARTIFACTS=${ARMD_BROWSER_ARTIFACTS}")

    # Calibrating a servo from the page, on a seeded simulated unit.
    add_test(NAME browser.calibration
             COMMAND ${ARMD_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/calibration.test.mjs)
    set_tests_properties(browser.calibration PROPERTIES
        LABELS browser
        RUN_SERIAL TRUE
        FIXTURES_REQUIRED armd_web
        TIMEOUT 240
        ENVIRONMENT "ARMD_BIN=$<TARGET_FILE:armd>;ARMD_WEB_ROOT=${ARMD_WEB_DIR}/dist;ARMD_ARTIFACTS=${ARMD_BROWSER_ARTIFACTS}")

    # The paper's analysis on the page: torques, payload, supply and workspace, live.
    add_test(NAME browser.analysis
             COMMAND ${ARMD_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/analysis.test.mjs)
    set_tests_properties(browser.analysis PROPERTIES
        LABELS browser
        RUN_SERIAL TRUE
        FIXTURES_REQUIRED armd_web
        TIMEOUT 240
        ENVIRONMENT "ARMD_BIN=$<TARGET_FILE:armd>;ARMD_WEB_ROOT=${ARMD_WEB_DIR}/dist;ARMD_ARTIFACTS=${ARMD_BROWSER_ARTIFACTS}")

    # Keep-out zones from the page: drawn, saved, a move into one refused and marked.
    add_test(NAME browser.keep-out
             COMMAND ${ARMD_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/keep-out.test.mjs)
    set_tests_properties(browser.keep-out PROPERTIES
        LABELS browser
        RUN_SERIAL TRUE
        FIXTURES_REQUIRED armd_web
        TIMEOUT 240
        ENVIRONMENT "ARMD_BIN=$<TARGET_FILE:armd>;ARMD_WEB_ROOT=${ARMD_WEB_DIR}/dist;ARMD_ARTIFACTS=${ARMD_BROWSER_ARTIFACTS}")

    # Programs from the page: taught by jogging, saved, checked, run, refused for a keep-out zone;
    # a file of every kind of step imported, edited, saved and exported.
    add_test(NAME browser.programs
             COMMAND ${ARMD_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/programs.test.mjs)
    set_tests_properties(browser.programs PROPERTIES
        LABELS browser
        RUN_SERIAL TRUE
        FIXTURES_REQUIRED armd_web
        TIMEOUT 300
        ENVIRONMENT "ARMD_BIN=$<TARGET_FILE:armd>;ARMD_WEB_ROOT=${ARMD_WEB_DIR}/dist;ARMD_ARTIFACTS=${ARMD_BROWSER_ARTIFACTS}")

    # Calibrating the IR sensor from the page: the sweep, live, on a simulated sensor unit.
    add_test(NAME browser.sensor
             COMMAND ${ARMD_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/sensor.test.mjs)
    set_tests_properties(browser.sensor PROPERTIES
        LABELS browser
        RUN_SERIAL TRUE
        FIXTURES_REQUIRED armd_web
        TIMEOUT 240
        ENVIRONMENT "ARMD_BIN=$<TARGET_FILE:armd>;ARMD_WEB_ROOT=${ARMD_WEB_DIR}/dist;ARMD_ARTIFACTS=${ARMD_BROWSER_ARTIFACTS}")

    # The plant view (`armd fleet serve`) of two cells publishing to a real mosquitto.
    find_program(ARMD_MOSQUITTO mosquitto REQUIRED)
    find_program(ARMD_MOSQUITTO_PASSWD mosquitto_passwd REQUIRED)
    add_test(NAME browser.fleet
             COMMAND ${ARMD_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/fleet.test.mjs)
    set_tests_properties(browser.fleet PROPERTIES
        LABELS browser
        RUN_SERIAL TRUE
        FIXTURES_REQUIRED armd_web
        TIMEOUT 300
        ENVIRONMENT "ARMD_BIN=$<TARGET_FILE:armd>;ARMD_WEB_ROOT=${ARMD_WEB_DIR}/dist;ARMD_ARTIFACTS=${ARMD_BROWSER_ARTIFACTS};ARMD_MOSQUITTO=${ARMD_MOSQUITTO};ARMD_MOSQUITTO_PASSWD=${ARMD_MOSQUITTO_PASSWD}")

    # Flashing from the page: armsim runs the Arduino bootloader in simavr beside `armd serve
    # --device`, which flashes the shipped image with avrdude (tests/flash's requirements).
    if(TARGET armsim AND DEFINED ARMFW_ELF)
        find_program(ARMD_AVRDUDE avrdude REQUIRED)
        find_file(ARMD_ARDUINO_BOOTLOADER ATmegaBOOT_168_atmega328.hex REQUIRED NO_DEFAULT_PATH
                  PATHS /usr/share/arduino/hardware/arduino/avr/bootloaders/atmega)
        add_test(NAME browser.firmware
                 COMMAND ${ARMD_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/firmware.test.mjs)
        set_tests_properties(browser.firmware PROPERTIES
            LABELS browser
            RUN_SERIAL TRUE
            FIXTURES_REQUIRED armd_web
            TIMEOUT 240
            ENVIRONMENT "ARMD_BIN=$<TARGET_FILE:armd>;ARMSIM_BIN=$<TARGET_FILE:armsim>;ARMFW_ELF=${ARMFW_ELF};ARDUINO_BOOTLOADER_HEX=${ARMD_ARDUINO_BOOTLOADER};ARMD_WEB_ROOT=${ARMD_WEB_DIR}/dist;ARMD_ARTIFACTS=${ARMD_BROWSER_ARTIFACTS}")
    endif()

    # The page over HTTPS, with a certificate made here for 127.0.0.1 by Debian's openssl (what an
    # owner would run, docs/server.md "HTTPS"); Node verifies the server against it.
    find_program(ARMD_OPENSSL openssl REQUIRED)
    set(ARMD_TLS_DIR ${CMAKE_BINARY_DIR}/artifacts/tls)
    add_test(NAME browser.tls-certificate
             COMMAND ${ARMD_OPENSSL} req -x509 -newkey ec
                     -pkeyopt ec_paramgen_curve:P-256 -nodes -days 2 -subj /CN=armd-test
                     -addext subjectAltName=IP:127.0.0.1,DNS:localhost
                     -keyout ${ARMD_TLS_DIR}/armd.key -out ${ARMD_TLS_DIR}/armd.crt)
    set_tests_properties(browser.tls-certificate PROPERTIES LABELS browser FIXTURES_SETUP armd_tls_cert TIMEOUT 30)
    file(MAKE_DIRECTORY ${ARMD_TLS_DIR})
    add_test(NAME browser.tls
             COMMAND ${ARMD_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/tls.test.mjs)
    set_tests_properties(browser.tls PROPERTIES
        LABELS browser
        RUN_SERIAL TRUE
        FIXTURES_REQUIRED "armd_web;armd_tls_cert"
        TIMEOUT 240
        ENVIRONMENT "ARMD_BIN=$<TARGET_FILE:armd>;ARMD_WEB_ROOT=${ARMD_WEB_DIR}/dist;ARMD_ARTIFACTS=${ARMD_BROWSER_ARTIFACTS};ARMD_TLS_CERT=${ARMD_TLS_DIR}/armd.crt;ARMD_TLS_KEY=${ARMD_TLS_DIR}/armd.key;NODE_EXTRA_CA_CERTS=${ARMD_TLS_DIR}/armd.crt")
endif()
