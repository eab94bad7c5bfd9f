#include "command_output.hpp"

#include <sys/wait.h>

#include <cstdio>

namespace armd::app::test {

Output run_command(const std::string& command_line) {
    Output out;
    const std::string command = command_line + " 2>&1 </dev/null";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return out;
    char buffer[512];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.text.append(buffer, n);
    const int status = ::pclose(pipe);
    out.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

Output armd(const std::string& args) { return run_command(std::string(ARMD_BINARY) + " " + args); }

}  // namespace armd::app::test
