#pragma once
// A program run as a child: stdin and stdout on pipes, stderr appended to a log file. The
// destructor kills and reaps it, so a test that fails half-way leaves no process behind.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace armd::reliability {

class ChildProcess {
public:
    ChildProcess(const std::vector<std::string>& args, const std::filesystem::path& log);
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    pid_t pid() const { return pid_; }
    // One line of its stdout, without the newline; nullopt at EOF or once the timeout passes.
    std::optional<std::string> read_line(std::chrono::milliseconds timeout);
    bool write_line(const std::string& line);
    // The exit status if it has ended by now (it is then reaped), else nullopt.
    std::optional<int> exited();
    // Sends `signal` and reaps it; the wait status. SIGKILL follows if it outlives the timeout.
    int stop(int signal, std::chrono::milliseconds timeout = std::chrono::seconds(10));

private:
    pid_t pid_ = -1;
    int stdin_ = -1;
    int stdout_ = -1;
    std::string buffer_;
};

}  // namespace armd::reliability
