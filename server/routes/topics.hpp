#pragma once
// The WebSocket topics of docs/rest.md fed from the domain's events: `ir` (each sample),
// `joints` (when a pulse or moving flag changes), `link` (state changes), `job` (every
// transition), `object` (each sorted object), `carried_object` (an object found in the jaws at
// a job's start), `firmware` (a flash's progress and outcome), `supply` (the supply's figures,
// when they change), `program_run` (a program run's every transition and step) and
// `program_step` (each step's start and end); `lease` is the server's own. Also the `jog_keepalive` message. bind() once:
// the device and the service live as long as the process.
#include <optional>
#include <nlohmann/json.hpp>

#include "api/server.hpp"
#include "routes/domain.hpp"

namespace armd::routes {

class Topics {
public:
    Topics(api::Server& server, Domain& domain);
    void bind();

private:
    void on_device(const device::DeviceState& state, const device::DeviceEvent& event);
    void keepalive(api::WsContext& ws, const nlohmann::json& message);

    api::Server& server_;
    Domain& d_;
    device::Subscription device_;
    device::Subscription jobs_;
    device::Subscription objects_;
    device::Subscription carried_;
    device::Subscription flash_;
    device::Subscription sweep_;
    device::Subscription program_runs_;
    device::Subscription program_steps_;
    nlohmann::json last_joints_;
    nlohmann::json last_supply_;
    std::optional<device::LinkState> last_link_;
};

}  // namespace armd::routes
