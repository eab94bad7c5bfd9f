#include "routes/routes.hpp"

#include <string>

#include "routes/domain_schemas.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

namespace {

std::string unwired(const Domain& d) {
    std::string names;
    const auto check = [&names](bool wired, const char* name) {
        if (wired) return;
        names += names.empty() ? "" : ", ";
        names += name;
    };
    check(d.store, "store");
    check(d.history, "history");
    check(d.device, "device");
    check(d.sorting, "sorting");
    check(d.motion_exec, "motion_exec");
    check(d.firmware, "firmware");
    check(d.calibrator, "calibrator");
    check(d.sensor_calibrator, "sensor_calibrator");
    check(static_cast<bool>(d.connect), "connect");
    check(static_cast<bool>(d.disconnect), "disconnect");
    return names;
}

}  // namespace

Status add_routes(api::Server& server, Domain& domain) {
    if (const auto names = unwired(domain); !names.empty())
        return make_error("domain_unwired", "the routes' domain lacks: " + names);
    add_domain_schemas(server.router());
    add_status_routes(server, domain);
    add_connection_routes(server, domain);
    add_jog_routes(server, domain);
    add_move_routes(server, domain);
    add_estop_routes(server, domain);
    add_firmware_routes(server, domain);
    add_calibration_routes(server, domain);
    add_sensor_calibration_routes(server, domain);
    add_job_routes(server, domain);
    add_history_routes(server, domain);
    add_arm_routes(server, domain);
    add_pose_routes(server, domain);
    add_keep_out_routes(server, domain);
    add_program_routes(server, domain);
    add_mode_routes(server, domain);
    add_sim_routes(server, domain);
    return Ok{};
}

}  // namespace armd::routes
