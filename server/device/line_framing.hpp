#pragma once
// Turning a byte stream into lines and lines into checked frames: `<body>*<crc>` with CR LF.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace armd::device {

// Splits received bytes at CR or LF; empty lines vanish (CR LF counts once). A line longer than
// the limit is noise, not a reply: it is dropped whole and counted.
class LineSplitter {
public:
    explicit LineSplitter(std::size_t max_line = 256) : max_line_(max_line) {}

    std::vector<std::string> feed(std::string_view bytes);
    std::uint64_t overlong_lines() const { return overlong_count_; }

private:
    std::size_t max_line_;
    std::string partial_;
    bool overlong_ = false;
    std::uint64_t overlong_count_ = 0;
};

// `N<seq> <command>*<CRC>\n`: the host's framing of one command.
std::string frame_command(std::uint16_t seq, std::string_view command);
// The body of a device line whose CRC matches, or nothing.
std::optional<std::string_view> checked_body(std::string_view line);

}  // namespace armd::device
