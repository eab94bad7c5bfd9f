#include "routes/topics.hpp"

#include "api/schema.hpp"
#include "routes/domain_json.hpp"
#include "routes/program_json.hpp"

namespace armd::routes {

using nlohmann::json;

namespace {

json carried_json(const sorting::CarriedObjectEvent& c) {
    json out = {{"job_id", c.job_id},
                {"from_job_id", c.from_job_id},
                {"phase", std::string(store::to_string(c.phase))},
                {"fate", std::string(sorting::to_string(c.fate))},
                {"height_mm", c.height_m * 1000}};
    if (c.object_id) out["object_id"] = *c.object_id;
    return out;
}

// Each topic with the schema of its data (components of domain_schemas.cpp); the document shows
// the whole message as components.schemas["ws.<topic>"].
struct TopicSpec {
    const char* name;
    api::TopicKind kind;
    const char* data;
};

constexpr TopicSpec kTopics[] = {
    {"ir", api::TopicKind::sample, "IrSample"},  {"joints", api::TopicKind::sample, "Arm"},
    {"link", api::TopicKind::event, "Link"},     {"job", api::TopicKind::event, "Job"},
    {"object", api::TopicKind::event, "SortedObject"}, {"carried_object", api::TopicKind::event, "CarriedObject"},
    {"firmware", api::TopicKind::event, "FirmwareFlash"}, {"sensor_sweep", api::TopicKind::event, "SensorSweep"},
    {"supply", api::TopicKind::sample, "Supply"}, {"program_run", api::TopicKind::event, "ProgramRun"},
    {"program_step", api::TopicKind::event, "ProgramStepEvent"},
};

}  // namespace

Topics::Topics(api::Server& server, Domain& domain) : server_(server), d_(domain) {
    using namespace api::schema;
    for (const auto& topic : kTopics) {
        server_.hub().add_topic(topic.name, topic.kind);
        server_.router().add_schema(std::string("ws.") + topic.name, topic_message(topic.name, ref(topic.data)));
    }
    server_.router().add_schema("ws.client.jog_keepalive", typed_message("jog_keepalive", {{"lease_id", string()}}));
    server_.router().add_schema("ws.reply.jog_keepalive", typed_message("jog_keepalive", {{"active", boolean()}, optional("deadman_ms", integer("ms"))}));
    server_.on_ws_message("jog_keepalive", [this](api::WsContext& ws, const json& message) { keepalive(ws, message); });
}

void Topics::bind() {
    last_link_.reset();
    last_joints_ = nullptr;
    last_supply_ = nullptr;
    device_ = d_.device->subscribe([this](const device::DeviceState& s, const device::DeviceEvent& e) { on_device(s, e); });
    jobs_ = d_.sorting->subscribe_jobs([this](const sorting::JobSnapshot& job) {
        (void)server_.hub().publish("job", job_json(job));
    });
    objects_ = d_.sorting->subscribe_objects([this](const store::SortedObject& object) {
        (void)server_.hub().publish("object", object_json(object));
    });
    flash_ = d_.firmware->subscribe([this](const flash::FlashStatus& flash) {
        (void)server_.hub().publish("firmware", flash_json(flash));
    });
    sweep_ = d_.sensor_calibrator->subscribe([this](const calibration::SweepStatus& sweep) {
        (void)server_.hub().publish("sensor_sweep", sweep_json(sweep));
    });
    program_runs_ = d_.programs->subscribe_runs([this](const programs::RunSnapshot& run) {
        (void)server_.hub().publish("program_run", program_run_json(run));
    });
    program_steps_ = d_.programs->subscribe_steps([this](const programs::StepEvent& event) {
        (void)server_.hub().publish("program_step", step_event_json(event));
    });
    carried_ = d_.sorting->subscribe_carried([this](const sorting::CarriedObjectEvent& carried) {
        (void)server_.hub().publish("carried_object", carried_json(carried));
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
        if (json supply = d_.supply(); supply != last_supply_) {
            (void)hub.publish("supply", supply);
            last_supply_ = std::move(supply);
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
    if (d_.motion_exec->keepalive()) {
        ws.reply({{"type", "jog_keepalive"}, {"active", true}, {"deadman_ms", sorting::MotionExecutor::kDeadman.count()}});
    } else {
        ws.reply({{"type", "jog_keepalive"}, {"active", false}});
    }
}

}  // namespace armd::routes
