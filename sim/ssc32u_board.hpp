#pragma once
// A simulated Lynxmotion SSC-32U servo controller: its ASCII command set as the Lynxmotion
// SSC-32U user guide describes it (moves and timed groups, pulse offsets, queries, analog and
// digital inputs, STOP), without armd's firmware: no banner, no watchdog, no limits, no current
// budget. Lines end at CR; replies are raw bytes, sent a fixed latency after the line's CR.
// Where the guide is silent, the choice is marked "unverified" here and in docs/simulator.md.
#include <array>
#include <cstdint>
#include <deque>
#include <string>

#include "sim/board.hpp"

namespace armd::sim {

// The guide: the push button selects one of these; 9600 is the default.
inline constexpr std::array<std::uint32_t, 3> kSsc32uBauds = {9600, 38400, 115'200};

struct Ssc32uSettings {
    std::uint32_t baud = 9600;  // 9600 (the board's default), 38400 or 115200
    char ir_input = 'A';        // the analog input the Sharp sensor is wired to, 'A'..'H'
};

class Ssc32uBoard final : public Board {
public:
    static constexpr int kChannels = 32;
    static constexpr int kInputs = 8;  // A..H

    // Throws std::invalid_argument for a baud the board cannot be set to or an input it lacks.
    explicit Ssc32uBoard(Ssc32uSettings settings);

    void set_output(Output output) override { output_ = std::move(output); }
    void reset(fw_reset_cause cause, std::uint32_t now_ms) override;
    void receive(std::string_view bytes, std::uint32_t now_ms) override;
    void advance_to(std::uint32_t now_ms) override;
    void ir_sample(double volts, std::uint16_t raw, std::uint32_t now_ms) override;
    std::array<double, 6> pulses_us() const override;
    bool real_time_only() const override { return false; }
    std::uint32_t uart_baud() const override { return settings_.baud; }
    bool times_its_uart() const override { return false; }

private:
    // A channel's pulse runs linearly from `from_us` at `start_ms` to `to_us` at `end_ms`
    // (to_us 0: no pulse); until end_ms the channel counts as moving, even when STOP has
    // halted it, since the guide's Q waits out the whole group's time.
    struct Channel {
        double from_us = 0;
        double to_us = 0;
        double start_ms = 0;
        double end_ms = 0;
        int offset_us = 0;
    };
    struct Reply {
        std::uint32_t due_ms;
        std::string bytes;
    };

    void take(char byte);
    void end_line();
    bool run_move(std::string_view line);
    bool run_offsets(std::string_view line);
    bool run_stop(std::string_view line);
    bool run_version(std::string_view line);
    bool run_query(std::string_view line);
    bool run_pulse_queries(std::string_view line);
    bool run_analog_reads(std::string_view line);
    bool run_digital_reads(std::string_view line);
    double pulse_now(int channel) const;
    bool moving_now(int channel) const;
    double input_volts(int input) const;
    void reply(std::string bytes);

    Ssc32uSettings settings_;
    Output output_;
    std::array<Channel, kChannels> channels_{};
    std::array<bool, kInputs> analog_{};  // switched to analog by its first V read
    double ir_volts_ = 0;
    std::string line_;
    bool overflowed_ = false;
    std::deque<Reply> replies_;
    std::uint32_t now_ms_ = 0;
};

}  // namespace armd::sim
