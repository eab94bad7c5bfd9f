#pragma once
// The real firmware image in simavr: the ATmega328P at 16 MHz runs armfw.elf; servo pulse widths
// are measured on the BotBoarduino's pins (D2, D3, D4, D10, D11, D12), the IR voltage is applied
// to ADC0 (A0), and the UART is fed at the byte rate of the baud the program set (UBRR0).
// Two ways to boot:
// - without a bootloader image, each reset waits a fixed delay before the program starts and
//   bytes arriving meanwhile are lost, as on an Arduino (and in CoreBoard);
// - with one (the Arduino bootloader as Intel HEX), the chip boots as a BotBoarduino does, with
//   BOOTRST programmed: every reset starts the bootloader at its own address, which talks STK500
//   to avrdude, writes the flash with SPM and jumps to the program when no one talks to it. The
//   flash, programmed or not, lives as long as the board.
#include <deque>
#include <filesystem>
#include <optional>
#include <string>

#include "sim/board.hpp"

struct avr_t;
struct avr_irq_t;

namespace armd::sim {

struct AvrImage {
    std::optional<std::filesystem::path> elf;         // the program in flash at power-on; none = blank
    std::optional<std::filesystem::path> bootloader;  // Intel HEX, placed at its own addresses
};

class AvrBoard final : public Board {
public:
    // Throws std::runtime_error if an image cannot be read, is neither, or the MCU cannot be made.
    AvrBoard(const AvrImage& image, std::uint32_t boot_delay_ms);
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
    std::uint32_t uart_baud() const override;
    bool times_its_uart() const override { return true; }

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
    void load_bootloader(const std::filesystem::path& hex);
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
    bool has_bootloader_ = false;
    fw_reset_cause cause_ = FW_RESET_POWER;  // what the next start_program reports in MCUSR
    bool booting_ = true;            // in reset or the modelled boot delay: nothing runs
    std::uint32_t boot_at_ms_ = 0;
};

}  // namespace armd::sim
