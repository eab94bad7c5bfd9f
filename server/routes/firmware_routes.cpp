// GET /api/firmware and POST /api/firmware/flash: the shipped image, the board's version, and
// flashing it (progress on the `firmware` topic); GET /api/doctor: the board's checks.
#include "api/schema.hpp"
#include "doctor/board_checks.hpp"
#include "routes/domain_json.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using nlohmann::json;

namespace {

const api::BodySpec kFlash{{{.name = "port", .type = api::FieldType::string, .minimum = 1,
                             .description = "the board's serial port; default: the one armd is connected to"},
                            {.name = "baud", .type = api::FieldType::integer, .one_of = {57600, 115200},
                             .description = "the bootloader's speed; default: 57600, then 115200"}}};

json firmware_json(const Domain& d) {
    const auto& shipped = d.firmware->shipped();
    const auto& banner = d.device->state().banner;
    return {{"shipped", shipped ? json{{"version", shipped->version ? json(*shipped->version) : json(nullptr)},
                                       {"bytes", shipped->bytes.size()}}
                                : json(nullptr)},
            {"shipped_error", shipped ? json(nullptr) : json(shipped.error().message)},
            {"board", banner ? json{{"version", banner->firmware_version}} : json(nullptr)},
            {"flash", flash_json(d.firmware->status())}};
}

api::Response flash(Domain& d, api::RequestContext& ctx) {
    const auto& body = ctx.body_fields();
    const std::string port = body.optional_string("port").value_or(d.device_url);
    if (port.empty()) return domain_error(make_field_error("no_such_port", "port", "no port given, and armd is connected to none"));
    if (const auto board = device::parse_board_url(port); board && board->kind == device::BoardKind::ssc32u)
        return domain_error(make_error(device::errors::unsupported,
                                       "an SSC-32U runs Lynxmotion's own firmware: armd's firmware is only for a "
                                       "BotBoarduino, and armd drives the SSC-32U as it is"));
    std::optional<std::uint32_t> baud;
    if (const auto b = body.optional_integer("baud")) baud = static_cast<std::uint32_t>(*b);
    if (auto started = d.firmware->start(port, baud); !started) return domain_error(started.error());
    return api::json_response(flash_json(d.firmware->status()), 202);
}

// The board's checks on armd's own link (the port is this process's): nothing moves.
boost::asio::awaitable<api::Response> doctor(Domain& d) {
    if (d.firmware->busy()) co_return domain_error(make_error("flash_running", "the board is being flashed"));
    doctor::Expectations expected;
    expected.settings = d.device->settings();
    if (const auto& shipped = d.firmware->shipped(); shipped) expected.firmware_version = shipped->version;
    json checks = json::array();
    bool all_ok = true;
    auto found = co_await doctor::check_board(*d.device, expected);
    found.push_back(doctor::check_calibration(doctor::calibration_state(d.calibrator->section(), d.sensor_calibrator->section())));
    for (const auto& check : found) {
        checks.push_back({{"name", check.name}, {"ok", check.ok}, {"found", check.found},
                          {"fix", check.ok ? json(nullptr) : json(check.fix)}});
        all_ok = all_ok && check.ok;
    }
    co_return api::json_response({{"ok", all_ok}, {"checks", checks}});
}

}  // namespace

void add_firmware_routes(api::Server& server, Domain& d) {
    using namespace api::schema;
    server.router().add("GET", "/api/firmware",
                        {.summary = "The firmware this armd ships, the board's, and the last flash",
                         .access = api::Access::public_read, .response_schema = ref("Firmware")},
                        api::SyncHandler([&d](api::RequestContext&) { return api::json_response(firmware_json(d)); }));
    server.router().add("POST", "/api/firmware/flash",
                        {.summary = "Flash the shipped firmware through the board's bootloader; progress on `firmware`",
                         .access = api::Access::control, .body = kFlash, .response_schema = ref("FirmwareFlash"),
                         .success_status = 202,
                         .errors = {{409, {"job_running", "flash_running", "port_busy"}},
                                    {422, {"no_such_port", "permission_denied", "no_image", "bad_hex", "too_large", "wrong_mcu",
                                           device::errors::unsupported}}}},
                        api::SyncHandler([&d](api::RequestContext& ctx) { return flash(d, ctx); }));
    const json check = object({{"name", text({"board", "firmware", "reset_cause", "settings", "servos", "sensor", "calibration"})},
                               {"ok", boolean()},
                               {"found", string()},
                               {"fix", with_description(nullable(string()), "what to do, when not ok")}});
    server.router().add("GET", "/api/doctor",
                        {.summary = "The board's checks before a sort: firmware, reset cause, EEPROM settings, servos, "
                                    "sensor, the servos' calibration; nothing moves",
                         .access = api::Access::public_read,
                         .response_schema = object({{"ok", boolean()}, {"checks", array(check)}}),
                         .errors = {{409, {"flash_running"}}}},
                        api::Handler([&d](api::RequestContext&) { return doctor(d); }));
}

}  // namespace armd::routes
