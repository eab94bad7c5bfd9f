#include "routes/http_errors.hpp"

#include <array>
#include <utility>

#include "device/command_error.hpp"

namespace armd::routes {
namespace {

constexpr std::array<std::pair<std::string_view, unsigned>, 30> kStatuses = {{
    {"job_running", 409},
    {"flash_running", 409},
    {"port_busy", 409},
    {"no_job", 409},
    {"invalid_transition", 409},
    {"job_not_running", 409},
    {"motion_running", 409},
    {"sweep_running", 409},
    {"zone_occupied", 409},
    {"no_run", 409},
    {"not_found", 404},
    {"unknown_job", 404},
    {"unknown_pose", 404},
    {"unknown_joint", 404},
    {"unknown_reference", 404},
    {"unknown_zone", 404},
    {"unknown_program", 404},
    {"unknown_run", 404},
    {"not_simulated", 404},
    {"invalid_request", 400},
    {"invalid_parameters", 400},
    {"invalid_filter", 400},
    {"invalid_json", 400},
    {"timeout", 503},
    {"busy", 503},
    {"config_unwritable", 500},
    {"config_unreadable", 500},
    {"config_syntax", 500},
    {"db_error", 500},
    {"schema_too_new", 500},
}};

}  // namespace

unsigned status_for(std::string_view code) {
    for (const auto& [name, status] : kStatuses) {
        if (name == code) return status;
    }
    return 422;
}

api::Response domain_error(const Error& error) { return api::error_response(status_for(error.code), error); }

std::vector<api::ErrorSpec> motion_errors() {
    api::ErrorSpec refused{422, {"position_unknown", "link_down", "board_reset", "limp", "joint_limit",
                                 "width_out_of_range", "out_of_reach", "below_table", "singular", "invalid_target",
                                 "invalid_argument", "pulse_out_of_range", "over_budget", "overloaded",
                                 "path_deviation", "keep_out", "stopped", "aborted", "emergency_stop", "interrupted", "fault"}};
    for (auto& code : device::errors::firmware_error_codes()) refused.codes.push_back(std::move(code));
    return {{409, {"motion_running", "job_running"}}, std::move(refused), {503, {"timeout"}}};
}

std::vector<api::ErrorSpec> with(std::vector<api::ErrorSpec> errors, std::initializer_list<api::ErrorSpec> more) {
    errors.insert(errors.end(), more);
    return errors;
}

}  // namespace armd::routes
