#include "device/board_url.hpp"

#include <algorithm>
#include <charconv>

namespace armd::device {
namespace {

constexpr std::string_view kSsc32uScheme = "ssc32u:";

Error bad(std::string_view url, const std::string& why) {
    return make_error("bad_url", std::string(url) + ": " + why);
}

Status apply_parameter(BoardUrl& board, std::string_view url, std::string_view parameter) {
    const auto eq = parameter.find('=');
    const auto name = parameter.substr(0, eq);
    const auto value = eq == std::string_view::npos ? std::string_view{} : parameter.substr(eq + 1);
    if (name == "baud") {
        std::uint32_t baud = 0;
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), baud);
        if (ec != std::errc{} || end != value.data() + value.size() ||
            std::ranges::find(kSsc32uBauds, baud) == kSsc32uBauds.end())
            return bad(url, "baud must be 9600, 38400 or 115200, not '" + std::string(value) + "'");
        board.baud = baud;
        return Ok{};
    }
    if (name == "ir") {
        if (value.size() != 1 || value[0] < 'A' || value[0] > 'H')
            return bad(url, "ir must name an analog input A..H, not '" + std::string(value) + "'");
        board.ir_input = value[0];
        return Ok{};
    }
    return bad(url, "unknown parameter '" + std::string(name) + "' (baud, ir)");
}

}  // namespace

std::string_view to_string(BoardKind kind) {
    switch (kind) {
        case BoardKind::botboarduino: return "botboarduino";
        case BoardKind::ssc32u: return "ssc32u";
    }
    return "?";
}

Result<BoardUrl> parse_board_url(std::string_view url) {
    BoardUrl board;
    if (!url.starts_with(kSsc32uScheme)) {
        if (url.empty()) return bad(url, "empty");
        board.transport = std::string(url);
        return board;
    }
    board.kind = BoardKind::ssc32u;
    auto rest = url.substr(kSsc32uScheme.size());
    const auto query = rest.find('?');
    board.transport = std::string(rest.substr(0, query));
    if (board.transport.empty()) return bad(url, "no port after ssc32u:");
    if (query == std::string_view::npos) return board;
    auto parameters = rest.substr(query + 1);
    while (!parameters.empty()) {
        const auto amp = parameters.find('&');
        if (auto applied = apply_parameter(board, url, parameters.substr(0, amp)); !applied) return applied.error();
        parameters = amp == std::string_view::npos ? std::string_view{} : parameters.substr(amp + 1);
    }
    return board;
}

}  // namespace armd::device
