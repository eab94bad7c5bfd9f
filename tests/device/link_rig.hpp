#pragma once
// A Device on the test's io_context talking through a real pty (or TCP) to a simulator on its
// own thread. Tests are coroutines run to completion with a generous deadline.
#include <gtest/gtest.h>

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/redirect_error.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "arm/config_loader.hpp"
#include "arm/inverse_kinematics.hpp"
#include "device/device.hpp"
#include "sim/sim_host.hpp"

// gtest's ASSERT_* end the test with `return`; a coroutine has to co_return. (GCC 12 cannot keep
// a string literal operand across a coroutine frame: literals go in as string_views.)
#define CO_ASSERT_TRUE(cond, ...)                                                   \
    do {                                                                            \
        if (!(cond)) {                                                              \
            ADD_FAILURE() << std::string_view("Expected: " #cond) __VA_OPT__(<< __VA_ARGS__); \
            co_return;                                                              \
        }                                                                           \
    } while (0)

namespace armd::device::testing {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

inline arm::ArmConfig shipped_arm() { return arm::load_arm_config(ARMD_CONFIG_DIR "/al5d.json").value(); }

inline sensor::SensorModel shipped_sensor() {
    std::ifstream in(ARMD_CONFIG_DIR "/al5d.json");
    return sensor::sensor_model_from_config(nlohmann::json::parse(in)).value();
}

inline sim::Scenario scenario(const std::string& name) {
    return sim::load_scenario(ARMD_CONFIG_DIR "/scenarios/" + name + ".json").value();
}

// Timings for a simulator at time factor 10: the firmware's watchdog runs on board time, so it
// is set well above what the heartbeat keeps alive.
inline DeviceOptions test_options(std::string url) {
    DeviceOptions options;
    options.url = std::move(url);
    options.settings = board_settings_from_arm(shipped_arm());
    options.settings.watchdog_ms = 5000;
    options.heartbeat_interval = std::chrono::milliseconds(100);
    options.banner_timeout = std::chrono::milliseconds(1500);
    return options;
}

// Link state changes with the time they were published.
class LinkLog {
public:
    LinkLog(asio::io_context& io, Device& device) : wake_(io) {
        subscription_ = device.subscribe([this](const DeviceState& s, const DeviceEvent& e) {
            if (e.kind == EventKind::link || e.kind == EventKind::board_reset) {
                entries_.push_back({s.link, e.kind, Clock::now()});
                wake_.cancel();
            }
        });
    }
    struct Entry {
        LinkState link;
        EventKind kind;
        Clock::time_point at;
    };
    // The first entry from index `from` on that matches, waiting up to the deadline.
    asio::awaitable<std::optional<Entry>> next(std::size_t from, std::function<bool(const Entry&)> match,
                                               std::chrono::milliseconds timeout) {
        const auto deadline = Clock::now() + timeout;
        for (;;) {
            for (std::size_t i = from; i < entries_.size(); ++i) {
                if (match(entries_[i])) co_return entries_[i];
            }
            if (Clock::now() >= deadline) co_return std::nullopt;
            wake_.expires_at(deadline);
            boost::system::error_code ec;
            co_await wake_.async_wait(asio::redirect_error(asio::use_awaitable, ec));
        }
    }
    std::size_t size() const { return entries_.size(); }

private:
    asio::steady_timer wake_;
    std::vector<Entry> entries_;
    Subscription subscription_;
};

// The board URL for a port: armd's firmware as it is, an SSC-32U's with its scheme and any query
// (board_url.hpp), which the tests of the SSC-32U's link set.
struct UrlForm {
    std::string scheme;
    std::string query;
};

struct LinkRig {
    explicit LinkRig(const std::string& scenario_name = "empty-area", sim::SimOptions sim_options = fast(),
                     bool over_tcp = false, UrlForm form = {})
        : link_path(unique_link_path()),
          sim(shipped_arm(), shipped_sensor(), scenario(scenario_name), with_ports(sim_options, over_tcp, link_path)),
          device(io.get_executor(),
                 rig_options(form.scheme +
                                 (over_tcp ? "tcp://127.0.0.1:" + std::to_string(*sim.tcp_port()) : link_path.string()) +
                                 form.query,
                             sim_options.time_factor),
                 shipped_arm(), shipped_sensor()),
          log(io, device) {}

    // An SSC-32U is polled on the host's clock, which the simulator's runs faster than.
    static DeviceOptions rig_options(std::string url, double time_factor) {
        auto options = test_options(std::move(url));
        options.board_time_factor = time_factor;
        return options;
    }

    static sim::SimOptions fast() {
        sim::SimOptions o;
        o.time_factor = 10.0;
        return o;
    }
    // The device opens the symlink: an unplugged pty comes back under a new /dev/pts number,
    // and the old number may by then belong to another test's simulator.
    static sim::SimOptions with_ports(sim::SimOptions o, bool tcp, const std::filesystem::path& link) {
        if (tcp) o.tcp_port = 0;
        o.pty_link = link;
        return o;
    }
    static std::filesystem::path unique_link_path() {
        static int count = 0;
        return std::filesystem::temp_directory_path() /
               ("armd-link-" + std::to_string(::getpid()) + "-" + std::to_string(++count));
    }

    // Runs the test body to completion; fails the test on a deadline or an exception.
    template <typename F>
    void run(F body, std::chrono::seconds deadline = std::chrono::seconds(60)) {
        bool done = false;
        std::exception_ptr failure;
        asio::co_spawn(io, body(), [&](std::exception_ptr e) {
            failure = e;
            done = true;
            device.stop();
            io.stop();
        });
        io.run_for(deadline);
        ASSERT_TRUE(done) << "test body did not finish within " << deadline.count() << " s";
        if (failure) std::rethrow_exception(failure);
    }

    asio::awaitable<void> ready() {
        device.start();
        const auto r = co_await device.wait_ready(std::chrono::seconds(10));
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message) << " / " << device.state().reason;
    }

    // Wall time on the test's io_context: the simulator's clock runs on meanwhile.
    asio::awaitable<void> pause(std::chrono::milliseconds wall) {
        asio::steady_timer timer(io, wall);
        co_await timer.async_wait(asio::use_awaitable);
    }
    // The pulse the simulated board gives a servo now, as the world sees it.
    double commanded_us(int channel) { return sim.truth()["servos"][static_cast<std::size_t>(channel)]["commanded_us"].get<double>(); }

    std::filesystem::path link_path;
    sim::SimHost sim;
    asio::io_context io;
    Device device;
    LinkLog log;
};

// Pulses (by channel) for a grip pose pointing down, through the arm's IK and calibration.
inline std::vector<arm::ServoTarget> pose_group(const arm::ArmConfig& arm, const arm::Pose& pose) {
    arm::JointVector start = arm::JointVector::Zero();
    start[1] = M_PI / 2;
    start[2] = -M_PI / 2;
    const auto q = arm::solve_ik(arm, pose, start).value();
    std::vector<arm::ServoTarget> group;
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& joint = arm.joints[static_cast<std::size_t>(i)];
        group.push_back({joint.channel, static_cast<int>(std::lround(arm::pulse_for_angle(joint.calibration, q[i]).value())), {}});
    }
    return group;
}

// A move group from channel, pulse pairs. (Built outside the co_await expression: GCC 12 cannot
// hold an initializer list's array in a coroutine frame.)
template <typename... Ints>
std::vector<arm::ServoTarget> group(Ints... channel_pulse_pairs) {
    const std::array<int, sizeof...(Ints)> flat{channel_pulse_pairs...};
    std::vector<arm::ServoTarget> targets;
    for (std::size_t i = 0; i + 1 < flat.size(); i += 2) targets.push_back({flat[i], flat[i + 1], {}});
    return targets;
}

inline arm::Pose measuring_pose() {
    arm::Pose pose;
    pose.position_m = {0.165, 0.0, 0.093};
    pose.pitch_rad = -M_PI / 2;
    return pose;
}

}  // namespace armd::device::testing
