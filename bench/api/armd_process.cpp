#include "armd_process.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace bench {

namespace fs = std::filesystem;

namespace {

sockaddr_in loopback(std::uint16_t port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return a;
}

bool port_accepts(std::uint16_t port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    const sockaddr_in a = loopback(port);
    const bool ok = ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
    ::close(fd);
    return ok;
}

fs::path make_temp_dir() {
    std::string pattern = (fs::temp_directory_path() / "armd-bench-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    return pattern;
}

// The child's stdout/stderr go to a log in the temp dir: the bench's own output stays a table.
[[noreturn]] void exec_armd(const std::string& binary, const fs::path& dir, std::uint16_t port, const ArmdArgs& given) {
    const int log = ::open((dir / "armd.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    if (given.end_with_bench) ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    std::vector<std::string> args = {binary, "serve", "--sim",
                                     "--listen", "127.0.0.1:" + std::to_string(port),
                                     "--db", given.db.empty() ? (dir / "armd.db").string() : given.db.string(),
                                     "--token-file", (dir / "armd.db.token").string(),
                                     "--config", (dir / "al5d.json").string(),
                                     "--scenario", given.scenario.string(),
                                     "--time-factor", std::to_string(given.time_factor),
                                     "--log-level", given.log_level};
    if (!given.web_root.empty()) {
        args.push_back("--web-root");
        args.push_back(given.web_root.string());
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
}

}  // namespace

std::uint16_t free_port() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a = loopback(0);
    socklen_t len = sizeof a;
    ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(fd);
    return ntohs(a.sin_port);
}

std::optional<double> cpu_seconds(pid_t pid, pid_t tid) {
    std::string path = "/proc/" + std::to_string(pid);
    if (tid != 0) path += "/task/" + std::to_string(tid);
    std::ifstream stat(path + "/stat");
    const std::string text((std::istreambuf_iterator<char>(stat)), {});
    // The command name may hold spaces: fields are counted after its closing parenthesis.
    const auto close = text.rfind(')');
    if (close == std::string::npos) return std::nullopt;
    std::istringstream fields(text.substr(close + 2));
    std::string skip;
    for (int field = 3; field < 14; ++field) fields >> skip;  // state .. cmajflt
    unsigned long utime = 0, stime = 0;
    fields >> utime >> stime;
    return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

long vm_kb(pid_t pid, const std::string& field) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
    return 0;
}

ArmdProcess::ArmdProcess(const std::string& binary, const ArmdArgs& args) : dir_(make_temp_dir()), port_(free_port()) {
    // A copy: teaching and calibration save into the config file.
    fs::copy_file(fs::path(ARMD_SOURCE_DIR) / "config/al5d.json", dir_ / "al5d.json");
    pid_ = ::fork();
    if (pid_ == 0) exec_armd(binary, dir_, port_, args);
}

ArmdProcess::~ArmdProcess() {
    if (pid_ > 0) {
        ::kill(pid_, SIGTERM);
        ::waitpid(pid_, nullptr, 0);
    }
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
}

bool ArmdProcess::wait_ready(int timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
        if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
            pid_ = -1;
            return false;
        }
        std::ifstream file(dir_ / "armd.db.token");
        if (port_accepts(port_) && std::getline(file, token_) && !token_.empty()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
}

}  // namespace bench
