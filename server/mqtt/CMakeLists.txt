# This cell on an MQTT broker (docs/fleet.md): the broker link (libmosquitto), the outbox's
# publisher, the cell's topics, Home Assistant discovery and requests over MQTT. Above routes:
# its payloads are the API's own shapes, and its requests go through the server's pipeline.
find_package(Boost 1.81 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)
find_package(nlohmann_json 3 REQUIRED)

add_library(armd_mqtt STATIC
    cell_publisher.cpp
    discovery.cpp
    mqtt_config.cpp
    mqtt_link.cpp
    outbox_publisher.cpp
    request_bridge.cpp)
target_link_libraries(armd_mqtt PUBLIC armd_routes armd_api armd_store armd_common nlohmann_json::nlohmann_json
    PRIVATE armd_log armd_config_file PkgConfig::LIBMOSQUITTO Threads::Threads)
armd_warnings(armd_mqtt)
