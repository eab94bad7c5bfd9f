#pragma once
// One registration function per route group, each in its own file.
#include "api/server.hpp"
#include "routes/domain.hpp"

namespace armd::routes {

void add_status_routes(api::Server& server, Domain& d);
void add_connection_routes(api::Server& server, Domain& d);
void add_jog_routes(api::Server& server, Domain& d);
void add_move_routes(api::Server& server, Domain& d);
void add_estop_routes(api::Server& server, Domain& d);
void add_firmware_routes(api::Server& server, Domain& d);
void add_calibration_routes(api::Server& server, Domain& d);
void add_sensor_calibration_routes(api::Server& server, Domain& d);
void add_job_routes(api::Server& server, Domain& d);
void add_history_routes(api::Server& server, Domain& d);
void add_arm_routes(api::Server& server, Domain& d);
void add_pose_routes(api::Server& server, Domain& d);
void add_keep_out_routes(api::Server& server, Domain& d);
void add_program_routes(api::Server& server, Domain& d);
void add_mode_routes(api::Server& server, Domain& d);
void add_sim_routes(api::Server& server, Domain& d);

}  // namespace armd::routes
