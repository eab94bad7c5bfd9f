#pragma once
// `armd serve --sim` as a child process on a free port, with its own temporary directory for
// the config copy (teaching saves into it), the database and the token file.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "client.hpp"

namespace armd::app::test {

class ServeProcess {
public:
    // Starts the server and waits until it answers with the link ready; `dir` reuses a
    // directory (and so the database) of an earlier process.
    explicit ServeProcess(std::vector<std::string> extra_args = {}, std::optional<std::filesystem::path> dir = {});
    ~ServeProcess();

    std::uint16_t port() const { return port_; }
    const std::string& token() const { return token_; }
    const std::filesystem::path& dir() const { return dir_; }
    // The address of the `page:` line this start printed.
    const std::string& printed_page() const { return page_; }
    std::string origin() const { return "http://127.0.0.1:" + std::to_string(port_); }
    // The token and the server's own Origin, plus a lease if given.
    Headers auth(const std::string& lease = {}) const;

    Reply get(const std::string& target) const;
    Reply post(const std::string& target, const nlohmann::json& body = nullptr, const std::string& lease = {}) const;
    std::string take_lease() const;

    // Sends SIGTERM and waits; the exit status, or -1 if it did not exit in time.
    int terminate();
    // SIGKILL, no shutdown at all: what a crash or a pulled plug does.
    void kill_hard();
    // Keeps the directory for a later process.
    void keep_dir() { keep_dir_ = true; }

private:
    // gtest's ASSERTs return, which a constructor cannot.
    void start(std::vector<std::string> extra_args);

    std::filesystem::path dir_;
    std::uint16_t port_ = 0;
    std::string token_;
    std::string page_;
    pid_t pid_ = -1;
    bool keep_dir_ = false;
};

// Polls `probe` until it returns true or the deadline passes.
bool eventually(const std::function<bool()>& probe, std::chrono::seconds deadline = std::chrono::seconds(30));

}  // namespace armd::app::test
