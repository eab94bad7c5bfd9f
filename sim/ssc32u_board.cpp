#include "sim/ssc32u_board.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace armd::sim {
namespace {

// The user guide: pulses 500-2500 µs.
constexpr double kMinPulseUs = 500;
constexpr double kMaxPulseUs = 2500;
constexpr std::uint32_t kMaxTimeMs = 65535;  // the guide; a larger T spoils the line (unverified)
constexpr std::int64_t kMaxOffsetUs = 100;    // the guide: PO within ±100 µs; clamped beyond (unverified)
constexpr char kEsc = 0x1B;                   // the guide: ESC cancels the line being received
// The guide gives no size. 256 bytes (spaces are not stored) hold a P move of all 32 channels
// with a T (at most 252 bytes) and many times the six-channel lines the arm needs; a longer
// line is discarded whole rather than run cut short (unverified).
constexpr std::size_t kLineBytes = 256;
// The guide: Q is answered 50 µs to 5 ms after its CR (QP typically within 100 µs), its
// transmit delay defaults to 600 µs. Board time here is whole milliseconds: 1 ms is the
// shortest delay it can tell from none and covers the 600 µs. The 70 µs pacing between bytes
// is not modelled: a reply's bytes go out together.
constexpr std::uint32_t kReplyLatencyMs = 1;
// The exact text is unverified (the guide documents VER without an example reply).
constexpr std::string_view kVersion = "SSC32-V2.50USB\r";
// The guide: inputs start digital with a ~50 kΩ pull-up; the first V read switches one to
// analog without it, and that read is not valid: it answers the pull-up's level (unverified).
constexpr double kPullUpVolts = 5.0;
constexpr std::uint8_t kFirstAnalogRead = 255;
// An analog input with nothing wired floats; forum reports show such inputs reading anything
// from 0 to near full scale. A fixed 0 V keeps runs repeatable (unverified).
constexpr double kFloatingVolts = 0.0;
// An AVR input reads high above 0.6 and low below 0.3 of its 5 V supply; halfway (assumed).
constexpr double kLogicHighVolts = 2.5;

// One servo of a move line: pulse 0 = off; speed 0 = none given (S0 counts as none: unverified).
struct Target {
    int channel;
    double pulse_us;
    std::uint32_t speed_us_per_s;
};

struct Move {
    std::vector<Target> targets;
    bool timed = false;  // S or T given: the group moves together, otherwise at once
    std::uint32_t time_ms = 0;
};

// Reads a line that has lost its spaces and been upper-cased.
class Cursor {
public:
    explicit Cursor(std::string_view text) : rest_(text) {}

    bool done() const { return rest_.empty(); }
    bool peek(char c) const { return !rest_.empty() && rest_.front() == c; }
    bool eat(std::string_view word) {
        if (!rest_.starts_with(word)) return false;
        rest_.remove_prefix(word.size());
        return true;
    }
    // Decimal digits; none, or more than 32 bits hold, is no number.
    std::optional<std::uint32_t> number() {
        std::uint32_t value = 0;
        const auto [end, ec] = std::from_chars(rest_.data(), rest_.data() + rest_.size(), value);
        if (ec != std::errc{}) return std::nullopt;
        rest_.remove_prefix(static_cast<std::size_t>(end - rest_.data()));
        return value;
    }
    std::optional<std::int64_t> signed_number() {
        const bool negative = eat("-");
        if (!negative) eat("+");
        const auto value = number();
        if (!value) return std::nullopt;
        return negative ? -static_cast<std::int64_t>(*value) : static_cast<std::int64_t>(*value);
    }
    std::optional<int> channel() {
        const auto value = number();
        if (!value || *value >= Ssc32uBoard::kChannels) return std::nullopt;
        return static_cast<int>(*value);
    }
    // One of the inputs from `first` to `last`, as its index from A.
    std::optional<int> input(char first, char last) {
        if (rest_.empty() || rest_.front() < first || rest_.front() > last) return std::nullopt;
        const int index = rest_.front() - 'A';
        rest_.remove_prefix(1);
        return index;
    }

private:
    std::string_view rest_;
};

// Forum reports (unverified): P0 turns the pulse off, a pulse outside the range is clamped to it.
double clamp_pulse(std::uint32_t pulse_us) {
    return pulse_us == 0 ? 0.0 : std::clamp(static_cast<double>(pulse_us), kMinPulseUs, kMaxPulseUs);
}

// `#<ch>P<pw>[S<spd>]` repeated, then at most one `T<ms>`, and nothing else.
std::optional<Move> parse_move(std::string_view line) {
    Cursor in(line);
    Move move;
    while (in.eat("#")) {
        const auto channel = in.channel();
        if (!channel || !in.eat("P") || in.peek('O')) return std::nullopt;
        const auto pulse = in.number();
        if (!pulse) return std::nullopt;
        Target target{*channel, clamp_pulse(*pulse), 0};
        if (in.eat("S")) {
            const auto speed = in.number();
            if (!speed) return std::nullopt;
            target.speed_us_per_s = *speed;
            move.timed = true;
        }
        move.targets.push_back(target);
    }
    if (in.eat("T")) {
        const auto time = in.number();
        if (!time || *time > kMaxTimeMs) return std::nullopt;
        move.time_ms = *time;
        move.timed = true;
    }
    if (move.targets.empty() || !in.done()) return std::nullopt;
    return move;
}

// The guide: every servo of a group with S or T starts and ends together, so the group takes
// as long as its slowest member needs: T, or one servo's travel at its own S. A servo that had
// no pulse has no travel: it jumps.
template <typename PulseNow>
double group_duration_ms(const Move& move, PulseNow pulse_now) {
    double duration = move.time_ms;
    for (const Target& target : move.targets) {
        const double from = pulse_now(target.channel);
        if (target.speed_us_per_s == 0 || from == 0 || target.pulse_us == 0) continue;
        duration = std::max(duration, std::abs(target.pulse_us - from) * 1000.0 / target.speed_us_per_s);
    }
    return duration;
}

std::uint8_t analog_value(double volts) {
    // The guide: volts = value × 5 / 256, 255 at 4.98 V and above.
    return static_cast<std::uint8_t>(std::clamp(std::floor(volts * 256.0 / 5.0), 0.0, 255.0));
}

}  // namespace

Ssc32uBoard::Ssc32uBoard(Ssc32uSettings settings) : settings_(settings) {
    if (std::find(kSsc32uBauds.begin(), kSsc32uBauds.end(), settings_.baud) == kSsc32uBauds.end())
        throw std::invalid_argument("SSC-32U baud must be 9600, 38400 or 115200, not " +
                                    std::to_string(settings_.baud));
    if (settings_.ir_input < 'A' || settings_.ir_input > 'H')
        throw std::invalid_argument(std::string("SSC-32U IR input must be A..H, not ") + settings_.ir_input);
}

// A power dip: outputs off, inputs digital again, moves, offsets and unsent replies forgotten.
// The baud is kept (the board keeps it in EEPROM). Nothing is printed.
void Ssc32uBoard::reset(fw_reset_cause, std::uint32_t now_ms) {
    channels_ = {};
    analog_ = {};
    line_.clear();
    overflowed_ = false;
    replies_.clear();
    now_ms_ = now_ms;
}

void Ssc32uBoard::receive(std::string_view bytes, std::uint32_t now_ms) {
    advance_to(now_ms);
    for (const char byte : bytes) take(byte);
}

void Ssc32uBoard::take(char byte) {
    switch (byte) {
    case '\r':
        end_line();
        return;
    case kEsc:
        line_.clear();
        overflowed_ = false;
        return;
    case '\n':
    case ' ':
    case '\t':
        return;  // the guide: spaces, tabs and line feeds are ignored
    default:
        break;
    }
    if (line_.size() == kLineBytes) overflowed_ = true;
    else line_.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(byte))));  // not case sensitive
}

// Each line is one kind of command (the guide: types cannot be mixed). The board has no error
// replies, so a line none of them takes is dropped without a word.
void Ssc32uBoard::end_line() {
    const std::string line = std::exchange(line_, {});
    if (std::exchange(overflowed_, false)) return;
    using Runner = bool (Ssc32uBoard::*)(std::string_view);
    for (const Runner run : {&Ssc32uBoard::run_move, &Ssc32uBoard::run_offsets, &Ssc32uBoard::run_stop,
                             &Ssc32uBoard::run_version, &Ssc32uBoard::run_query, &Ssc32uBoard::run_pulse_queries,
                             &Ssc32uBoard::run_analog_reads, &Ssc32uBoard::run_digital_reads}) {
        if ((this->*run)(line)) return;
    }
}

bool Ssc32uBoard::run_move(std::string_view line) {
    const auto move = parse_move(line);
    if (!move) return false;
    const double duration =
        move->timed ? group_duration_ms(*move, [this](int channel) { return pulse_now(channel); }) : 0.0;
    for (const Target& target : move->targets) {
        Channel& channel = channels_[static_cast<std::size_t>(target.channel)];
        const double from = pulse_now(target.channel);
        channel.from_us = from != 0 && target.pulse_us != 0 ? from : target.pulse_us;
        channel.to_us = target.pulse_us;
        channel.start_ms = now_ms_;
        channel.end_ms = now_ms_ + duration;
    }
    return true;
}

// `#<ch>PO<±µs>` repeated. The offset replaces the last one (the guide; a forum report that
// repeated POs add up is unverified).
bool Ssc32uBoard::run_offsets(std::string_view line) {
    Cursor in(line);
    std::vector<std::pair<int, int>> offsets;
    while (in.eat("#")) {
        const auto channel = in.channel();
        if (!channel || !in.eat("PO")) return false;
        const auto offset = in.signed_number();
        if (!offset) return false;
        offsets.emplace_back(*channel, static_cast<int>(std::clamp(*offset, -kMaxOffsetUs, kMaxOffsetUs)));
    }
    if (offsets.empty() || !in.done()) return false;
    for (const auto& [channel, offset] : offsets) channels_[static_cast<std::size_t>(channel)].offset_us = offset;
    return true;
}

// `STOP <n>`: the servo holds where its pulse is; its group's time runs on (end_ms kept).
bool Ssc32uBoard::run_stop(std::string_view line) {
    Cursor in(line);
    if (!in.eat("STOP")) return false;
    const auto channel = in.channel();
    if (!channel || !in.done()) return false;
    Channel& stopped = channels_[static_cast<std::size_t>(*channel)];
    stopped.from_us = stopped.to_us = pulse_now(*channel);
    stopped.start_ms = now_ms_;
    return true;
}

bool Ssc32uBoard::run_version(std::string_view line) {
    if (line != "VER") return false;
    reply(std::string(kVersion));
    return true;
}

bool Ssc32uBoard::run_query(std::string_view line) {
    if (line != "Q") return false;
    bool moving = false;
    for (int channel = 0; channel < kChannels; ++channel) moving = moving || moving_now(channel);
    reply(moving ? "+" : ".");
    return true;
}

// `QP<ch>` repeated: one byte each, the pulse in tens of µs, without its offset (unverified).
bool Ssc32uBoard::run_pulse_queries(std::string_view line) {
    Cursor in(line);
    std::string bytes;
    while (in.eat("QP")) {
        const auto channel = in.channel();
        if (!channel) return false;
        bytes.push_back(static_cast<char>(static_cast<std::uint8_t>(pulse_now(*channel) / 10)));
    }
    if (bytes.empty() || !in.done()) return false;
    reply(std::move(bytes));
    return true;
}

// `VA`..`VH` repeated: one byte each.
bool Ssc32uBoard::run_analog_reads(std::string_view line) {
    Cursor in(line);
    std::vector<int> inputs;
    while (in.eat("V")) {
        const auto input = in.input('A', 'H');
        if (!input) return false;
        inputs.push_back(*input);
    }
    if (inputs.empty() || !in.done()) return false;
    std::string bytes;
    for (const int input : inputs) {
        auto& analog = analog_[static_cast<std::size_t>(input)];
        bytes.push_back(static_cast<char>(analog ? analog_value(input_volts(input)) : kFirstAnalogRead));
        analog = true;
    }
    reply(std::move(bytes));
    return true;
}

// `A`..`F` (G and H are analog only) in any number: ASCII '0' or '1' each. The latching reads
// (`AL`..) are not modelled.
bool Ssc32uBoard::run_digital_reads(std::string_view line) {
    Cursor in(line);
    std::string bytes;
    while (const auto input = in.input('A', 'F')) {
        bytes.push_back(input_volts(*input) >= kLogicHighVolts ? '1' : '0');
    }
    if (bytes.empty() || !in.done()) return false;
    reply(std::move(bytes));
    return true;
}

double Ssc32uBoard::pulse_now(int channel) const {
    const Channel& ch = channels_[static_cast<std::size_t>(channel)];
    if (now_ms_ >= ch.end_ms) return ch.to_us;
    return ch.from_us + (ch.to_us - ch.from_us) * (now_ms_ - ch.start_ms) / (ch.end_ms - ch.start_ms);
}

bool Ssc32uBoard::moving_now(int channel) const {
    return now_ms_ < channels_[static_cast<std::size_t>(channel)].end_ms;
}

// The sensor drives its input, analog or digital (its output stage outweighs a 50 kΩ pull-up);
// any other input is at the pull-up's level until a V read takes the pull-up away.
double Ssc32uBoard::input_volts(int input) const {
    if (input == settings_.ir_input - 'A') return ir_volts_;
    return analog_[static_cast<std::size_t>(input)] ? kFloatingVolts : kPullUpVolts;
}

void Ssc32uBoard::reply(std::string bytes) { replies_.push_back({now_ms_ + kReplyLatencyMs, std::move(bytes)}); }

void Ssc32uBoard::advance_to(std::uint32_t now_ms) {
    now_ms_ = now_ms;
    while (!replies_.empty() && replies_.front().due_ms <= now_ms_) {
        if (output_) output_(replies_.front().bytes);
        replies_.pop_front();
    }
}

void Ssc32uBoard::ir_sample(double volts, std::uint16_t, std::uint32_t now_ms) {
    advance_to(now_ms);
    ir_volts_ = volts;
}

// The offset moves the output, not the commanded pulse; the output stays within 500-2500 µs
// (unverified).
std::array<double, 6> Ssc32uBoard::pulses_us() const {
    std::array<double, 6> pulses{};
    for (std::size_t ch = 0; ch < pulses.size(); ++ch) {
        const double pulse = pulse_now(static_cast<int>(ch));
        if (pulse != 0) pulses[ch] = std::clamp(pulse + channels_[ch].offset_us, kMinPulseUs, kMaxPulseUs);
    }
    return pulses;
}

}  // namespace armd::sim
