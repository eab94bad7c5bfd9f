# Asio, Beast and Boost.System are header-only in 1.81.
find_package(Boost 1.81 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL 3 REQUIRED)

# Beast itself is compiled only in listener.cpp, http_session.cpp and websocket_session.cpp (and
# OpenSSL, for HTTPS, there and in tls_context.cpp); the
# rest (routing, auth, lease, hub, static files, metrics) is plain C++ so route code stays quick
# to build.
add_library(armd_api STATIC
    admission.cpp
    api_token.cpp
    auth_throttle.cpp
    body_spec.cpp
    builtin_routes.cpp
    control_lease.cpp
    http_session.cpp
    listener.cpp
    metrics.cpp
    openapi.cpp
    host_policy.cpp
    origin_policy.cpp
    path_resolver.cpp
    process_metrics.cpp
    request_context.cpp
    request_pipeline.cpp
    response.cpp
    router.cpp
    schema.cpp
    server.cpp
    static_files.cpp
    tls_context.cpp
    websocket_session.cpp
    ws_hub.cpp)
target_link_libraries(armd_api
    PUBLIC armd_common armd_log Boost::headers nlohmann_json::nlohmann_json
    PRIVATE OpenSSL::SSL Threads::Threads)
# On the one file that reads them, so a new version rebuilds only it.
set_source_files_properties(process_metrics.cpp PROPERTIES COMPILE_DEFINITIONS
    "ARMD_VERSION=\"${ARMD_VERSION}\";ARMD_COMPILER=\"${ARMD_COMPILER}\"")
# Boost and json headers come in as SYSTEM (imported targets), so their warnings are not ours.
armd_warnings(armd_api)
