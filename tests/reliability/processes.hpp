#pragma once
// The two programs of a crash round, each its own process: armsim (the arm and its world, which
// outlive armd) and `armd serve` on the armsim pty. Both throw std::runtime_error, with the
// reason, when they fail to come up.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../app/client.hpp"
#include "child_process.hpp"

namespace armd::reliability {

class Armsim {
public:
    Armsim(const std::filesystem::path& scenario, const std::filesystem::path& link, double time_factor,
           const std::filesystem::path& log);
    ~Armsim();
    // The simulator's ground truth ({"cmd":"truth"}, docs/simulator.md).
    nlohmann::json truth();
    const std::filesystem::path& link() const { return link_; }

private:
    std::filesystem::path link_;
    ChildProcess process_;
};

struct ArmdSetup {
    std::filesystem::path device;
    std::filesystem::path db;
    std::filesystem::path config;
    double time_factor = 1;
    std::filesystem::path log;
};

class Armd {
public:
    // Starts `armd serve` and returns once it answers with the link ready.
    explicit Armd(const ArmdSetup& setup);

    app::test::Reply get(const std::string& target) const;
    app::test::Reply post(const std::string& target, const nlohmann::json& body, const std::string& lease = {}) const;
    std::uint16_t port() const { return port_; }
    const std::string& token() const { return token_; }
    std::string origin() const { return "http://127.0.0.1:" + std::to_string(port_); }
    // How long the start took, up to the link being ready.
    std::chrono::milliseconds start_time() const { return start_time_; }
    // kill -9, and reaped.
    void kill();

private:
    void read_token(const ArmdSetup& setup);
    void wait_until_ready(const ArmdSetup& setup);

    std::uint16_t port_;
    bool first_start_;
    std::string token_;
    std::chrono::milliseconds start_time_{0};
    ChildProcess process_;
};

}  // namespace armd::reliability
