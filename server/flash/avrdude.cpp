#include "flash/avrdude.hpp"

#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/redirect_error.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/this_coro.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <array>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <optional>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "common/log.hpp"

namespace armd::flash {
namespace {

namespace asio = boost::asio;
using namespace std::chrono_literals;

std::vector<std::string> arguments(const AvrdudeRequest& r) {
    return {"avrdude", "-p", "m328p", "-c", "arduino", "-P", r.port, "-b", std::to_string(r.baud),
            "-x", "attempts=" + std::to_string(r.sync_attempts), "-D", "-U", "flash:w:" + r.hex.string() + ":i"};
}

// avrdude draws each phase as "Writing | ####...# | 100% 1.78s": 50 marks, one per 2 %.
class ProgressReader {
public:
    explicit ProgressReader(ProgressFn progress) : progress_(std::move(progress)) {}

    void feed(std::string_view chunk) {
        for (const char c : chunk) {
            text_.push_back(c);
            if (c == '#' && in_bar_) {
                report(std::min(100, ++marks_ * 2));
            } else if (c == '|') {
                in_bar_ = !in_bar_ && start_bar();
            }
        }
    }
    const std::string& text() const { return text_; }

private:
    bool start_bar() {
        const auto line_start = text_.rfind('\n');
        const std::string_view line = std::string_view(text_).substr(line_start == std::string::npos ? 0 : line_start + 1);
        marks_ = 0;
        if (line.starts_with("Writing")) phase_ = FlashPhase::writing;
        else if (line.starts_with("Reading") && phase_ == FlashPhase::writing) phase_ = FlashPhase::verifying;
        else return false;  // the signature read, or another bar that is not the image
        report(0);
        return true;
    }
    void report(int percent) {
        if (progress_) progress_({phase_, percent});
    }

    ProgressFn progress_;
    std::string text_;
    FlashPhase phase_ = FlashPhase::connecting;
    bool in_bar_ = false;
    int marks_ = 0;
};

bool contains(const std::string& text, std::string_view what) { return text.find(what) != std::string::npos; }

std::string last_error_line(const std::string& output) {
    std::string found;
    std::size_t start = 0;
    while (start < output.size()) {
        const auto end = output.find('\n', start);
        const std::string line = output.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (contains(line, "error")) found = line;
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return found.empty() ? "avrdude failed without saying why" : found;
}

struct Child {
    pid_t pid = -1;
    int output = -1;  // read end of the pipe for its stdout and stderr
};

// fork and exec rather than posix_spawn, for the one thing posix_spawn cannot ask: that avrdude
// die with armd (PR_SET_PDEATHSIG). armd's watch below stops it when the port goes; an armd
// killed mid-flash takes its watch with it, and an orphaned avrdude would spin on the dead port
// for ever. Between fork and exec the child makes only async-signal-safe calls (armd has threads).
Result<Child> spawn(const AvrdudeRequest& request) {
    int pipe_fds[2];
    if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return make_error("flash_failed", "cannot make a pipe for avrdude");
    int exec_error[2];  // the child's errno if exec fails; closed unwritten by a successful exec
    if (::pipe2(exec_error, O_CLOEXEC) != 0) {
        ::close(pipe_fds[0]);
        ::close(pipe_fds[1]);
        return make_error("flash_failed", "cannot make a pipe for avrdude");
    }
    const auto args = arguments(request);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(127);  // armd died before the line above took effect
        const int null = ::open("/dev/null", O_RDONLY);
        ::dup2(null, STDIN_FILENO);
        ::dup2(pipe_fds[1], STDOUT_FILENO);
        ::dup2(pipe_fds[1], STDERR_FILENO);
        ::execvp("avrdude", argv.data());
        const int error = errno;
        (void)!::write(exec_error[1], &error, sizeof error);
        ::_exit(127);
    }
    ::close(pipe_fds[1]);
    ::close(exec_error[1]);
    int error = pid < 0 ? errno : 0;
    if (pid > 0 && ::read(exec_error[0], &error, sizeof error) != static_cast<ssize_t>(sizeof error)) error = 0;
    ::close(exec_error[0]);
    if (error != 0) {
        ::close(pipe_fds[0]);
        if (pid > 0) ::waitpid(pid, nullptr, 0);
        if (error == ENOENT) return make_error("avrdude_missing", "avrdude is not installed: apt-get install avrdude");
        return make_error("flash_failed", std::string("cannot start avrdude: ") + std::strerror(error));
    }
    return Child{pid, pipe_fds[0]};
}

// avrdude, left alone, never gives up on a port that went away mid-flash: on a hung-up tty
// read() returns 0 at once and its receive loop spins. Checked five times a second, and stopped
// when the port is gone (a USB adapter unplugged, the simulator's pty closed), when it has been
// silent for kStall once writing began (a page is written in well under a second), or at the
// request's time limit. Shared with the timer's handler, which may outlive run_avrdude's frame.
constexpr auto kWatchPeriod = 200ms;
constexpr auto kStall = 10s;

struct RunWatch : std::enable_shared_from_this<RunWatch> {
    RunWatch(asio::any_io_executor executor, pid_t child, const AvrdudeRequest& request)
        : timer(std::move(executor)),
          pid(child),
          port(request.port),
          limit(request.time_limit),
          deadline(std::chrono::steady_clock::now() + request.time_limit) {}

    void arm() {
        timer.expires_after(kWatchPeriod);
        timer.async_wait([self = shared_from_this()](boost::system::error_code ec) {
            if (ec || self->finished) return;
            self->stopped = self->verdict();
            if (self->stopped) ::kill(self->pid, SIGTERM);
            else self->arm();
        });
    }
    std::optional<Error> verdict() const {
        const auto now = std::chrono::steady_clock::now();
        std::error_code ignored;
        if (!std::filesystem::exists(port, ignored)) {
            return make_error("flash_interrupted", port + " went away during the flash; plug the board back in "
                                                          "and flash again (the bootloader is untouched)");
        }
        if (writing && now - last_output > kStall) {
            return make_error("flash_interrupted", "the board stopped answering during the flash on " + port +
                                                       "; flash again (the bootloader is untouched)");
        }
        if (now > deadline) {
            return make_error("flash_timeout", "avrdude did not finish within " + std::to_string(limit.count()) + " s");
        }
        return std::nullopt;
    }
    void finish() {
        finished = true;
        timer.cancel();
    }

    asio::steady_timer timer;
    pid_t pid;
    std::string port;
    std::chrono::seconds limit;
    std::chrono::steady_clock::time_point deadline;
    std::chrono::steady_clock::time_point last_output = std::chrono::steady_clock::now();
    bool writing = false;
    bool finished = false;
    std::optional<Error> stopped;
};

// avrdude has closed its output: it is exiting, so the wait is short; polled, not blocked on.
asio::awaitable<int> exit_status(pid_t pid) {
    asio::steady_timer poll(co_await asio::this_coro::executor);
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
        poll.expires_after(10ms);
        co_await poll.async_wait(asio::use_awaitable);
    }
    co_return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

const char* to_string(FlashPhase phase) {
    switch (phase) {
    case FlashPhase::connecting: return "connecting";
    case FlashPhase::writing: return "writing";
    case FlashPhase::verifying: return "verifying";
    }
    return "connecting";
}

Error classify_avrdude_failure(const std::string& output, const AvrdudeRequest& request) {
    const std::string at = request.port + " at " + std::to_string(request.baud) + " baud";
    if (contains(output, "verification error") || contains(output, "mismatch")) {
        return make_error("verify_failed", "the flash read back differs from the image: " + last_error_line(output));
    }
    // Once writing has begun, any failure leaves part of the program written: the bootloader
    // sits above it and is never written, so the next flash starts over.
    if (contains(output, "Writing |")) {
        return make_error("flash_interrupted", "the flash stopped part way on " + at + ": " + last_error_line(output) +
                                                   "; the bootloader is untouched, flash again");
    }
    if (contains(output, "not in sync") || contains(output, "not responding")) {
        return make_error("not_in_sync", "no bootloader answered on " + at);
    }
    if (contains(output, "cannot open port") || contains(output, "can't open device") || contains(output, "ser_open()")) {
        return make_error("open_failed", "avrdude could not open " + request.port + ": " + last_error_line(output));
    }
    if (contains(output, "signature") && (contains(output, "expected") || contains(output, "Expected"))) {
        return make_error("wrong_mcu", "the board on " + request.port + " is not an ATmega328P: " + last_error_line(output));
    }
    return make_error("flash_failed", last_error_line(output));
}

asio::awaitable<Status> run_avrdude(AvrdudeRequest request, ProgressFn progress) {
    auto child = spawn(request);
    if (!child) co_return child.error();
    const auto executor = co_await asio::this_coro::executor;
    asio::posix::stream_descriptor output(executor, child->output);
    const auto watch = std::make_shared<RunWatch>(executor, child->pid, request);
    watch->arm();
    ProgressReader reader([&](const AvrdudeProgress& p) {
        if (p.phase != FlashPhase::connecting) watch->writing = true;
        if (progress) progress(p);
    });
    std::array<char, 512> buffer{};
    for (;;) {
        boost::system::error_code ec;
        const std::size_t n = co_await output.async_read_some(asio::buffer(buffer), asio::redirect_error(asio::use_awaitable, ec));
        if (ec) break;
        watch->last_output = std::chrono::steady_clock::now();
        reader.feed({buffer.data(), n});
    }
    const int code = co_await exit_status(child->pid);
    watch->finish();
    if (watch->stopped) co_return *watch->stopped;
    if (code != 0) {
        // Its own words, for whoever reads the log of a flash that failed.
        const std::string& text = reader.text();
        log::warn("flash.avrdude_failed", {{"port", request.port}, {"baud", static_cast<long long>(request.baud)},
                                           {"exit", static_cast<long long>(code)},
                                           {"output", text.substr(text.size() > 1500 ? text.size() - 1500 : 0)}});
        co_return classify_avrdude_failure(text, request);
    }
    co_return Ok{};
}

}  // namespace armd::flash
