#pragma once
// One `armd serve --sim` child on a free loopback port, with its own temp db, token and config
// copy, so the bench never touches the operator's state. Stopped (SIGTERM, then reaped) on
// destruction.
#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace bench {

// A free loopback TCP port: bound to 0, read back, closed.
std::uint16_t free_port();

// utime+stime in seconds of a process (tid == pid: its main thread only; tid 0: all threads),
// from /proc/<pid>[/task/<tid>]/stat.
std::optional<double> cpu_seconds(pid_t pid, pid_t tid = 0);

// A "Vm..." field of /proc/<pid>/status in kB (VmRSS, VmHWM); 0 if absent.
long vm_kb(pid_t pid, const std::string& field);

// What may differ between runs; the defaults are bench_server's.
struct ArmdArgs {
    std::filesystem::path scenario = std::filesystem::path(ARMD_SOURCE_DIR) / "config/scenarios/default.json";
    double time_factor = 1.0;
    std::string log_level = "warn";
    // The history database; empty: a fresh one in the temp directory. The token file stays there.
    std::filesystem::path db;
    // The page's directory (--web-root); empty: armd's default.
    std::filesystem::path web_root;
    // SIGTERM to armd when the bench dies without its destructors (killed, not thrown out of).
    bool end_with_bench = false;
};

class ArmdProcess {
public:
    explicit ArmdProcess(const std::string& binary) : ArmdProcess(binary, ArmdArgs{}) {}
    ArmdProcess(const std::string& binary, const ArmdArgs& args);
    ~ArmdProcess();
    ArmdProcess(const ArmdProcess&) = delete;
    ArmdProcess& operator=(const ArmdProcess&) = delete;

    // Waits until the port accepts connections and the token file exists.
    bool wait_ready(int timeout_s);
    pid_t pid() const { return pid_; }
    std::uint16_t port() const { return port_; }
    const std::string& token() const { return token_; }
    const std::filesystem::path& dir() const { return dir_; }
    std::filesystem::path log_file() const { return dir_ / "armd.log"; }

private:
    std::filesystem::path dir_;
    std::uint16_t port_ = 0;
    pid_t pid_ = -1;
    std::string token_;
};

}  // namespace bench
