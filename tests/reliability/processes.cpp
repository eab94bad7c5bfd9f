#include "processes.hpp"

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <thread>

namespace armd::reliability {

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::vector<std::string> armsim_args(const std::filesystem::path& scenario, const std::filesystem::path& link,
                                     double time_factor) {
    return {ARMSIM_BINARY, "--scenario", scenario.string(), "--config", ARMD_CONFIG_DIR "/al5d.json",
            "--time-factor", std::to_string(time_factor), "--link", link.string()};
}

std::vector<std::string> armd_args(const ArmdSetup& s, std::uint16_t port) {
    return {ARMD_BINARY, "serve", "--device", s.device.string(), "--db", s.db.string(),
            "--listen", "127.0.0.1:" + std::to_string(port), "--config", s.config.string(),
            "--time-factor", std::to_string(s.time_factor), "--log-level", "warn"};
}

std::filesystem::path token_file(const ArmdSetup& setup) { return std::filesystem::path(setup.db) += ".token"; }

}  // namespace

Armsim::Armsim(const std::filesystem::path& scenario, const std::filesystem::path& link, double time_factor,
               const std::filesystem::path& log)
    : link_(link), process_(armsim_args(scenario, link, time_factor), log) {
    const auto ready = process_.read_line(20s);
    if (!ready || nlohmann::json::parse(*ready, nullptr, false).value("event", "") != "ready")
        throw std::runtime_error("armsim did not print its ready line; see " + log.string());
}

Armsim::~Armsim() { process_.stop(SIGTERM); }

nlohmann::json Armsim::truth() {
    if (!process_.write_line(R"({"cmd":"truth"})")) throw std::runtime_error("armsim's stdin is closed");
    const auto reply = process_.read_line(10s);
    if (!reply) throw std::runtime_error("armsim did not answer {\"cmd\":\"truth\"} within 10 s");
    auto answer = nlohmann::json::parse(*reply, nullptr, false);
    if (!answer.is_object() || answer.value("ok", false) != true)
        throw std::runtime_error("armsim refused truth: " + *reply);
    return answer["truth"];
}

Armd::Armd(const ArmdSetup& setup)
    : port_(armd::app::test::free_loopback_port()), first_start_(!std::filesystem::exists(token_file(setup))),
      process_(armd_args(setup, port_), setup.log) {
    const auto started = Clock::now();
    read_token(setup);
    wait_until_ready(setup);
    start_time_ = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - started);
}

// The first start prints the new token once; later starts leave it in the token file.
void Armd::read_token(const ArmdSetup& setup) {
    if (first_start_) {
        const std::string prefix = "api token: ";
        const auto line = process_.read_line(20s);
        if (line && line->starts_with(prefix)) token_ = line->substr(prefix.size());
    } else {
        std::ifstream(token_file(setup)) >> token_;
    }
    if (token_.size() != 64) throw std::runtime_error("armd gave no token; see " + setup.log.string());
}

void Armd::wait_until_ready(const ArmdSetup& setup) {
    const auto end = Clock::now() + 20s;
    while (Clock::now() < end) {
        if (const auto status = process_.exited())
            throw std::runtime_error("armd exited during its start with wait status " + std::to_string(*status) +
                                     "; see " + setup.log.string());
        const auto reply = get("/api/status");
        if (reply.status == 200 && reply.json()["link"]["state"] == "ready") return;
        std::this_thread::sleep_for(10ms);  // a poll interval: the link state has no event over HTTP
    }
    throw std::runtime_error("armd's link did not become ready within 20 s; see " + setup.log.string());
}

app::test::Reply Armd::get(const std::string& target) const {
    return app::test::http(port_, "GET", target, {{"X-Api-Key", token_}, {"Origin", origin()}});
}

app::test::Reply Armd::post(const std::string& target, const nlohmann::json& body, const std::string& lease) const {
    app::test::Headers headers = {{"X-Api-Key", token_}, {"Origin", origin()}};
    if (!lease.empty()) headers.emplace_back("X-Lease-Id", lease);
    return app::test::http(port_, "POST", target, headers, body.is_null() ? "" : body.dump());
}

void Armd::kill() { process_.stop(SIGKILL); }

}  // namespace armd::reliability
