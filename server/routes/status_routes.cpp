// GET /api/status and GET /api/ports.
#include "api/schema.hpp"
#include "device/serial_ports.hpp"
#include "routes/domain_json.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using nlohmann::json;

namespace {

json ports_json() {
    json ports = json::array();
    for (const auto& port : device::list_ports()) {
        ports.push_back({{"path", port.path},
                         {"description", port.description},
                         {"usb_vendor_id", port.usb_vendor_id ? json(*port.usb_vendor_id) : json(nullptr)},
                         {"usb_product_id", port.usb_product_id ? json(*port.usb_product_id) : json(nullptr)},
                         {"serial", port.serial_number},
                         {"manufacturer", port.manufacturer},
                         {"product", port.product}});
    }
    return ports;
}

json ports_schema() {
    using namespace api::schema;
    return array(object({{"path", string()},
                         {"description", string()},
                         {"usb_vendor_id", nullable(integer())},
                         {"usb_product_id", nullable(integer())},
                         {"serial", string()},
                         {"manufacturer", string()},
                         {"product", string()}}));
}

}  // namespace

void add_status_routes(api::Server& server, Domain& d) {
    server.router().add("GET", "/api/status",
                        {.summary = "Link, device, joints, gripper, grip pose, latest IR reading, job, supply, lease, MQTT link",
                         .access = api::Access::public_read, .response_schema = api::schema::ref("Status")},
                        api::SyncHandler([&server, &d](api::RequestContext&) {
                            return api::json_response(status_json(d, server.lease_state()));
                        }));
    server.router().add("GET", "/api/ports",
                        {.summary = "Serial ports the host sees", .access = api::Access::public_read,
                         .response_schema = ports_schema()},
                        api::SyncHandler([](api::RequestContext&) { return api::json_response(ports_json()); }));
}

}  // namespace armd::routes
