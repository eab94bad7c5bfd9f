// The server's side of the wire: bytes from the board through the line splitter, the CRC check
// and the line decoder, as DeviceCore::on_read does it. Besides memory and UB errors it checks
// that splitting does not depend on how reads chunk the stream and that framing round-trips.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "device/crc16.hpp"
#include "device/device_messages.hpp"
#include "device/line_framing.hpp"

namespace {

using namespace armd::device;

// The limit of the session's splitter (LineSplitter's default), passed explicitly so the
// length check below cannot drift from it.
constexpr std::size_t kMaxLine = 256;

[[noreturn]] void fail(const char* what, std::string_view detail) {
    std::fprintf(stderr, "device_line_fuzzer: %s: \"%.*s\"\n", what, static_cast<int>(detail.size()),
                 detail.data());
    std::abort();
}

std::string with_crc(std::string_view body) {
    char tail[6];
    std::snprintf(tail, sizeof tail, "*%04X", crc16_ccitt_false(body));
    return std::string(body) + tail;
}

void decode(const std::string& line) {
    if (line.empty() || line.size() > kMaxLine || line.find_first_of("\r\n") != std::string::npos)
        fail("the splitter produced a malformed line", line);
    // Most fuzzed lines fail the CRC, so the decoder also sees each line as if it had passed.
    (void)parse_device_line(line);
    if (const auto body = checked_body(line)) (void)parse_device_line(*body);

    const std::string line_with_crc = with_crc(line);
    const auto checked = checked_body(line_with_crc);
    if (!checked || *checked != line) fail("a line with its own CRC did not check out", line);
    auto framed = frame_command(7, line);
    framed.pop_back();  // the '\n'
    const auto command = checked_body(framed);
    if (!command || *command != "N7 " + line) fail("frame_command did not round-trip", line);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);

    LineSplitter whole(kMaxLine);
    const auto lines = whole.feed(bytes);
    for (const auto& line : lines) decode(line);

    // The same bytes in reads of 1, 2, 3, ... bytes must give the same lines.
    LineSplitter chunked(kMaxLine);
    std::vector<std::string> pieces;
    for (std::size_t at = 0, n = 1; at < size; at += n, ++n) {
        for (auto& line : chunked.feed(bytes.substr(at, n))) pieces.push_back(std::move(line));
    }
    if (pieces != lines || chunked.overlong_lines() != whole.overlong_lines())
        fail("splitting depends on read boundaries", bytes);
    return 0;
}
