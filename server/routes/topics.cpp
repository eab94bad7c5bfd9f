#include "routes/topics.hpp"

#include "routes/domain_json.hpp"
#include "routes/manual_motion.hpp"

namespace armd::routes {

using nlohmann::json;

Topics::Topics(api::Server& server, Domain& domain) : server_(server), d_(domain) {
    auto& hub = server_.hub();
    hub.add_topic("ir", api::TopicKind::sample);
    hub.add_topic("joints", api::TopicKind::sample);
    hub.add_topic("link", api::TopicKind::event);
    hub.add_topic("job", api::TopicKind::event);
    hub.add_topic("object", api::TopicKind::event);
    server_.on_ws_message("jog_keepalive", [this](api::WsContext& ws, const json& message) { keepalive(ws, message); });
}

void Topics::bind() {
    last_link_.reset();
    last_joints_ = nullptr;
    device_ = d_.device->subscribe([this](const device::DeviceState& s, const device::DeviceEvent& e) { on_device(s, e); });
    jobs_ = d_.sorting->subscribe_jobs([this](const sorting::JobSnapshot& job) {
        (void)server_.hub().publish("job", job_json(job));
    });
    objects_ = d_.sorting->subscribe_objects([this](const store::SortedObject& object) {
        (void)server_.hub().publish("object", object_json(object));
    });
}

void Topics::on_device(const device::DeviceState& s, const device::DeviceEvent& e) {
    auto& hub = server_.hub();
    if (e.kind == device::EventKind::ir_sample) {
        if (const auto latest = s.ir.latest(1); !latest.empty()) (void)hub.publish("ir", ir_json(latest.front()));
    }
    if (e.kind == device::EventKind::link && last_link_ != s.link) {
        last_link_ = s.link;
        (void)hub.publish("link", link_json(s, d_.device_url));
    }
    // Status reports come every report period whether or not anything moved; only changes go out.
    if (e.kind == device::EventKind::status || e.kind == device::EventKind::link) {
        json joints = {{"joints", joints_json(d_.arm, s)}, {"gripper", gripper_json(d_.arm, s)}, {"pose", pose_json(d_.arm, s)}};
        if (joints != last_joints_) {
            (void)hub.publish("joints", joints);
            last_joints_ = std::move(joints);
        }
    }
}

// The lease holder's keepalive; anyone else is told, and the jog is not kept.
void Topics::keepalive(api::WsContext& ws, const json& message) {
    const auto id = message.find("lease_id");
    const auto now = api::ControlLease::Clock::now();
    const bool holder = id != message.end() && id->is_string() &&
                        server_.lease().check(id->get<std::string>(), now) == api::ControlLease::Verdict::granted;
    if (!holder) {
        ws.reply({{"type", "error"}, {"code", "lease_required"}, {"message", "jog_keepalive needs the lease_id of the holder"}});
        return;
    }
    server_.lease().renew(id->get<std::string>(), now);
    // Answered either way, so a client sees the dead-man's window it has left, or that the jog is over.
    if (d_.manual->keepalive()) {
        ws.reply({{"type", "jog_keepalive"}, {"active", true}, {"deadman_ms", ManualMotion::kDeadman.count()}});
    } else {
        ws.reply({{"type", "jog_keepalive"}, {"active", false}});
    }
}

}  // namespace armd::routes
