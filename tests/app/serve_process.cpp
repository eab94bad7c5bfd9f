#include "serve_process.hpp"

#include <algorithm>

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <regex>
#include <thread>

namespace armd::app::test {

namespace {

std::filesystem::path fresh_dir() {
    std::random_device seed;
    auto dir = std::filesystem::temp_directory_path() / ("armd-app-" + std::to_string(seed()));
    std::filesystem::create_directories(dir);
    return dir;
}

// What the child prints on stdout until it listens: the `page: <address>` line ends it.
std::string read_until_page(int fd, std::chrono::seconds deadline) {
    std::string output;
    const auto end = std::chrono::steady_clock::now() + deadline;
    const std::regex line("(^|\n)page: [^\n]*\n");
    while (std::chrono::steady_clock::now() < end) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 200) <= 0) continue;
        char buffer[256];
        const auto n = ::read(fd, buffer, sizeof buffer);
        if (n <= 0) break;
        output.append(buffer, static_cast<std::size_t>(n));
        if (std::regex_search(output, line)) break;
    }
    return output;
}

std::string first_match(const std::string& text, const std::regex& pattern) {
    std::smatch match;
    return std::regex_search(text, match, pattern) ? match[1].str() : std::string{};
}

}  // namespace

bool eventually(const std::function<bool()>& probe, std::chrono::seconds deadline) {
    const auto end = std::chrono::steady_clock::now() + deadline;
    while (std::chrono::steady_clock::now() < end) {
        if (probe()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a poll interval, not a wait for time to pass
    }
    return probe();
}

ServeProcess::ServeProcess(std::vector<std::string> extra_args, std::optional<std::filesystem::path> dir)
    : dir_(dir ? *dir : fresh_dir()), port_(free_loopback_port()) {
    start(std::move(extra_args));
}

void ServeProcess::start(std::vector<std::string> extra_args) {
    const bool first = !std::filesystem::exists(dir_ / "al5d.json");
    if (first) std::filesystem::copy_file(ARMD_CONFIG_DIR "/al5d.json", dir_ / "al5d.json");
    std::vector<std::string> args = {ARMD_BINARY, "serve", "--sim", "--listen", "127.0.0.1:" + std::to_string(port_),
                                     "--db", (dir_ / "armd.db").string(), "--config", (dir_ / "al5d.json").string(),
                                     "--log-level", "warn"};
    if (std::ranges::find(extra_args, "--time-factor") == extra_args.end()) args.insert(args.end(), {"--time-factor", "20"});
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    int out[2];
    ASSERT_EQ(::pipe(out), 0);
    pid_ = ::fork();
    if (pid_ == 0) {
        ::dup2(out[1], STDOUT_FILENO);
        const int log = ::open((dir_ / "armd.log").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0600);
        ::dup2(log, STDERR_FILENO);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    ::close(out[1]);
    const std::string printed = read_until_page(out[0], std::chrono::seconds(20));
    ::close(out[0]);
    page_ = first_match(printed, std::regex("page: ([^\n]*)\n"));
    if (first) {
        token_ = first_match(printed, std::regex("api token: ([0-9a-f]{64})\n"));
    } else {
        std::ifstream in(dir_ / "armd.db.token");
        std::getline(in, token_);
    }
    ASSERT_EQ(token_.size(), 64u) << "no token printed; see " << (dir_ / "armd.log");
    ASSERT_FALSE(page_.empty()) << "no page address printed; see " << (dir_ / "armd.log");
    ASSERT_TRUE(eventually([&] {
        const auto status = get("/api/status");
        return status.status == 200 && status.json()["link"]["state"] == "ready";
    })) << "the link never became ready; see " << (dir_ / "armd.log");
}

ServeProcess::~ServeProcess() {
    if (pid_ > 0) terminate();
    std::error_code ec;
    if (!keep_dir_) std::filesystem::remove_all(dir_, ec);
}

Headers ServeProcess::auth(const std::string& lease) const {
    Headers headers = {{"X-Api-Key", token_}, {"Origin", origin()}};
    if (!lease.empty()) headers.emplace_back("X-Lease-Id", lease);
    return headers;
}

Reply ServeProcess::get(const std::string& target) const { return http(port_, "GET", target, auth()); }

Reply ServeProcess::post(const std::string& target, const nlohmann::json& body, const std::string& lease) const {
    return http(port_, "POST", target, auth(lease), body.is_null() ? "" : body.dump());
}

std::string ServeProcess::take_lease() const {
    const auto reply = post("/api/lease");
    EXPECT_EQ(reply.status, 200) << reply.body;
    return reply.json().value("lease_id", "");
}

int ServeProcess::terminate() {
    if (pid_ <= 0) return -1;
    ::kill(pid_, SIGTERM);
    int status = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(40);
    while (std::chrono::steady_clock::now() < end) {
        if (::waitpid(pid_, &status, WNOHANG) == pid_) {
            pid_ = -1;
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a poll interval: waitpid has no timeout
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return -1;
}

void ServeProcess::kill_hard() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
}

}  // namespace armd::app::test
