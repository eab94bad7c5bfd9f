#pragma once
// A command run to its end through the shell, as an operator runs it: its exit status and
// everything it printed.
#include <string>

namespace armd::app::test {

struct Output {
    int status = -1;   // -1: it did not exit normally, or could not be started
    std::string text;  // stdout and stderr
};

// `command_line` through /bin/sh, stderr joined to stdout, stdin empty.
Output run_command(const std::string& command_line);

// `armd ARGS`, the binary this build made.
Output armd(const std::string& args);

inline bool has(const Output& out, const std::string& text) { return out.text.find(text) != std::string::npos; }

}  // namespace armd::app::test
