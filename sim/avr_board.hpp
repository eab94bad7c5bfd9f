#pragma once
// The real firmware image in simavr: the ATmega328P at 16 MHz runs armfw.elf; servo pulse widths
// are measured on the BotBoarduino's pins (D2, D3, D4, D10, D11, D12), the IR voltage is applied
// to ADC0 (A0), and the UART is fed at 115,200 baud's byte rate. After power-on and every reset
// the bootloader's delay passes before the program starts, and bytes arriving meanwhile are
// lost, as on an Arduino (and in CoreBoard).
#include <deque>
#include <filesystem>
#include <string>

#include "sim/board.hpp"

struct avr_t;
struct avr_irq_t;

namespace armd::sim {

class AvrBoard final : public Board {
public:
    // Throws std::runtime_error if the image cannot be read or the MCU cannot be made.
    AvrBoard(const std::filesystem::path& elf, std::uint32_t boot_delay_ms);
    ~AvrBoard() override;
    AvrBoard(const AvrBoard&) = delete;
    AvrBoard& operator=(const AvrBoard&) = delete;

    void set_output(Output output) override { output_ = std::move(output); }
    void reset(fw_reset_cause cause, std::uint32_t now_ms) override;
    void receive(std::string_view bytes, std::uint32_t now_ms) override;
    void advance_to(std::uint32_t now_ms) override;
    void ir_sample(double volts, std::uint16_t raw, std::uint32_t now_ms) override;
    std::array<double, 6> pulses_us() const override;
    bool real_time_only() const override { return true; }

private:
    struct PinWatch {
        AvrBoard* board = nullptr;
        int channel = 0;
        std::uint64_t rise_cycle = 0;
        std::uint64_t last_pulse_cycle = 0;
        double pulse_us = 0.0;
    };
    static void on_uart_byte(avr_irq_t* irq, std::uint32_t value, void* param);
    static void on_uart_xon(avr_irq_t* irq, std::uint32_t value, void* param);
    static void on_uart_xoff(avr_irq_t* irq, std::uint32_t value, void* param);
    static void on_pin(avr_irq_t* irq, std::uint32_t value, void* param);
    void feed_uart();
    void start_program();

    avr_t* avr_ = nullptr;
    Output output_;
    std::array<PinWatch, 6> pins_{};
    std::deque<std::uint8_t> rx_;
    std::uint64_t next_rx_cycle_ = 0;
    bool rx_ready_ = true;
    std::int64_t cycle_offset_ = 0;  // avr cycle = offset + board ms * cycles per ms
    std::uint32_t boot_delay_ms_;
    bool booting_ = true;            // in reset or the bootloader: the program does not run
    std::uint32_t boot_at_ms_ = 0;
};

}  // namespace armd::sim
