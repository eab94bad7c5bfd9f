# The plant view (docs/fleet.md "Plant view"): every cell's figures from the broker, for
# `armd fleet` (a terminal table or JSON lines) and `armd fleet serve` (a page). Above mqtt: it
# reads through the same link the cells publish with, and serves through the api's server.
find_package(Boost 1.81 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(armd_fleet STATIC
    fleet_api.cpp
    fleet_json.cpp
    fleet_subscriber.cpp
    fleet_table.cpp
    fleet_view.cpp
    snapshot_pacer.cpp)
target_link_libraries(armd_fleet PUBLIC armd_mqtt armd_api armd_common Boost::headers nlohmann_json::nlohmann_json
    PRIVATE armd_routes armd_log armd_time_text)
armd_warnings(armd_fleet)
