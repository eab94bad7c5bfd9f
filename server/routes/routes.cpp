#include "routes/routes.hpp"

#include "routes/domain_schemas.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

void add_routes(api::Server& server, Domain& domain) {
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
    add_mode_routes(server, domain);
    add_sim_routes(server, domain);
}

}  // namespace armd::routes
