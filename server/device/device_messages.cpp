#include "device/device_messages.hpp"

#include <charconv>
#include <sstream>
#include <vector>

namespace armd::device {
namespace {

template <typename T>
std::optional<T> number(std::string_view text) {
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
    return value;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= text.size(); ++i) {
        if (i == text.size() || text[i] == separator) {
            parts.push_back(text.substr(start, i - start));
            start = i + 1;
        }
    }
    return parts;
}

bool starts_with(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

// `ok[ N<seq>]` or `error:<code>[ N<seq>] <text>`.
std::optional<ReplyLine> parse_reply(std::string_view body) {
    ReplyLine reply;
    std::string_view rest;
    if (body == "ok" || starts_with(body, "ok ")) {
        reply.ok = true;
        rest = body.substr(2);
    } else if (starts_with(body, "error:")) {
        const auto end = body.find(' ');
        const auto code = number<int>(body.substr(6, end == std::string_view::npos ? body.npos : end - 6));
        if (!code) return std::nullopt;
        reply.code = *code;
        rest = end == std::string_view::npos ? std::string_view{} : body.substr(end);
    } else {
        return std::nullopt;
    }
    if (starts_with(rest, " N")) {
        const auto end = rest.find(' ', 1);
        const auto seq = number<std::uint16_t>(rest.substr(2, end == rest.npos ? rest.npos : end - 2));
        if (!seq) return std::nullopt;
        reply.seq = seq;
        rest = end == rest.npos ? std::string_view{} : rest.substr(end);
    }
    if (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
    if (reply.ok && !rest.empty()) return std::nullopt;
    reply.text = std::string(rest);
    return reply;
}

std::optional<BannerLine> parse_banner(std::string_view body) {
    std::istringstream in{std::string(body)};
    std::string armfw, proto, ch, caps, reset;
    BannerLine banner;
    in >> armfw >> banner.firmware_version >> proto >> banner.protocol >> ch >> banner.channels >> caps >>
        banner.caps >> reset >> banner.reset_cause;
    if (!in || armfw != "ARMFW" || proto != "proto" || ch != "ch" || caps != "caps" || reset != "reset")
        return std::nullopt;
    return banner;
}

std::optional<FirmwareState> parse_state(std::string_view name) {
    if (name == "Idle") return FirmwareState::idle;
    if (name == "Run") return FirmwareState::run;
    if (name == "Estop") return FirmwareState::estop;
    if (name == "Alarm") return FirmwareState::alarm;
    return std::nullopt;
}

bool parse_status_field(std::string_view field, StatusLine& status) {
    if (starts_with(field, "P:")) {
        const auto values = split(field.substr(2), ',');
        if (values.size() != channel_count) return false;
        for (int ch = 0; ch < channel_count; ++ch) {
            const auto pulse = number<std::uint16_t>(values[static_cast<std::size_t>(ch)]);
            if (!pulse) return false;
            status.pulses_us[static_cast<std::size_t>(ch)] = *pulse;
        }
        return true;
    }
    if (starts_with(field, "M:")) {
        const auto flags = field.substr(2);
        if (flags.size() != channel_count || flags.find_first_not_of("01") != flags.npos) return false;
        for (std::size_t ch = 0; ch < channel_count; ++ch) status.moving[ch] = flags[ch] == '1';
        return true;
    }
    if (starts_with(field, "IR:")) {
        const auto values = split(field.substr(3), ',');
        if (values.size() != 2) return false;
        const auto raw = number<std::uint16_t>(values[0]);
        const auto time = number<std::uint32_t>(values[1]);
        if (!raw || !time) return false;
        status.ir_raw = *raw;
        status.ir_time_ms = *time;
        return true;
    }
    if (starts_with(field, "T:")) {
        const auto now = number<std::uint32_t>(field.substr(2));
        if (now) status.now_ms = *now;
        return now.has_value();
    }
    return false;
}

std::optional<StatusLine> parse_status(std::string_view body) {
    if (body.size() < 2 || body.front() != '<' || body.back() != '>') return std::nullopt;
    const auto fields = split(body.substr(1, body.size() - 2), '|');
    StatusLine status;
    const auto state = parse_state(fields.front());
    if (!state) return std::nullopt;
    status.state = *state;
    for (std::size_t i = 1; i < fields.size(); ++i) {
        if (!parse_status_field(fields[i], status)) return std::nullopt;
    }
    return status;
}

std::optional<IrLine> parse_ir(std::string_view body) {
    if (!starts_with(body, "IR:")) return std::nullopt;
    const auto values = split(body.substr(3), ',');
    if (values.size() != 2) return std::nullopt;
    const auto raw = number<std::uint16_t>(values[0]);
    const auto time = number<std::uint32_t>(values[1]);
    if (!raw || !time) return std::nullopt;
    return IrLine{*raw, *time};
}

std::optional<AlarmLine> parse_alarm(std::string_view body) {
    if (!starts_with(body, "ALARM:")) return std::nullopt;
    const auto space = body.find(' ');
    const auto code = number<int>(body.substr(6, space == body.npos ? body.npos : space - 6));
    if (!code) return std::nullopt;
    return AlarmLine{*code, space == body.npos ? std::string{} : std::string(body.substr(space + 1))};
}

}  // namespace

DeviceLine parse_device_line(std::string_view body) {
    if (auto reply = parse_reply(body)) return *reply;
    if (auto status = parse_status(body)) return *status;
    if (auto ir = parse_ir(body)) return *ir;
    if (auto alarm = parse_alarm(body)) return *alarm;
    if (auto banner = parse_banner(body)) return *banner;
    return TextLine{std::string(body)};
}

std::string_view to_string(FirmwareState state) {
    switch (state) {
        case FirmwareState::idle: return "Idle";
        case FirmwareState::run: return "Run";
        case FirmwareState::estop: return "Estop";
        case FirmwareState::alarm: return "Alarm";
    }
    return "?";
}

}  // namespace armd::device
