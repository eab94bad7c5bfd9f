#pragma once
// A simulated servo board as the world and the port see it: bytes in and out, servo pulses
// out, the IR sensor's voltage in, reset. A BotBoarduino running armd's firmware, as its portable
// core on the host (CoreBoard) or the real .elf in simavr (AvrBoard); or a stock Lynxmotion
// SSC-32U with its own command set (Ssc32uBoard).
#include <array>
#include <cstdint>
#include <functional>
#include <string_view>

#include "fw_core.h"

namespace armd::sim {

class Board {
public:
    using Output = std::function<void(std::string_view bytes)>;

    virtual ~Board() = default;
    // Where the board's UART output goes.
    virtual void set_output(Output output) = 0;
    // A hardware reset (DTR pulse, reset button) at board time now_ms.
    virtual void reset(fw_reset_cause cause, std::uint32_t now_ms) = 0;
    virtual void receive(std::string_view bytes, std::uint32_t now_ms) = 0;
    // Runs the board up to board time now_ms (servo frames, firmware time).
    virtual void advance_to(std::uint32_t now_ms) = 0;
    // A new output of the IR sensor: its voltage and, for boards without an ADC model, the
    // converted value.
    virtual void ir_sample(double volts, std::uint16_t raw, std::uint32_t now_ms) = 0;
    // The pulse each servo is getting, in microseconds; 0 = none.
    virtual std::array<double, 6> pulses_us() const = 0;
    // Whether the board paces itself to real time (simavr) rather than the simulator's clock.
    virtual bool real_time_only() const = 0;
    // The speed its UART runs at now: a client at another speed sees garbage (line_speed.hpp).
    virtual std::uint32_t uart_baud() const = 0;
    // Whether its UART already takes a frame's time per byte (simavr's does); for the others the
    // simulator paces the line at uart_baud().
    virtual bool times_its_uart() const = 0;
};

}  // namespace armd::sim
