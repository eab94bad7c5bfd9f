#include "device/line_framing.hpp"

#include <charconv>
#include <cstdio>

#include "device/crc16.hpp"

namespace armd::device {

std::vector<std::string> LineSplitter::feed(std::string_view bytes) {
    std::vector<std::string> lines;
    for (const char c : bytes) {
        if (c == '\r' || c == '\n') {
            if (overlong_) ++overlong_count_;
            else if (!partial_.empty()) lines.push_back(std::move(partial_));
            partial_.clear();
            overlong_ = false;
        } else if (!overlong_) {
            if (partial_.size() == max_line_) {
                overlong_ = true;
                partial_.clear();
            } else {
                partial_.push_back(c);
            }
        }
    }
    return lines;
}

std::string frame_command(std::uint16_t seq, std::string_view command) {
    std::string body = "N" + std::to_string(seq) + " " + std::string(command);
    char crc[8];
    std::snprintf(crc, sizeof crc, "*%04X\n", crc16_ccitt_false(body));
    return body + crc;
}

std::optional<std::string_view> checked_body(std::string_view line) {
    const auto star = line.rfind('*');
    if (star == std::string_view::npos || line.size() - star != 5) return std::nullopt;
    unsigned value = 0;
    const char* first = line.data() + star + 1;
    const char* last = line.data() + line.size();
    const auto [end, ec] = std::from_chars(first, last, value, 16);
    if (ec != std::errc{} || end != last) return std::nullopt;
    const auto body = line.substr(0, star);
    if (crc16_ccitt_false(body) != value) return std::nullopt;
    return body;
}

}  // namespace armd::device
