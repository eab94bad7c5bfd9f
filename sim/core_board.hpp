#pragma once
// The firmware's portable core (armd_fw_core) behind a simulated board: the same protocol,
// limits and watchdog code as the AVR image. Servo frames every 20 ms of board time; after a
// reset the bootloader's delay passes before the core starts and prints its banner, and bytes
// arriving meanwhile are lost, as on an Arduino. Like the AVR's receive interrupt, every byte
// meets fw_rt_estop before the core's fw_rx: "!!" holds the outputs and calls fw_estop.
#include <cstddef>
#include <memory>
#include <vector>

#include "sim/board.hpp"

namespace armd::sim {

class CoreBoard final : public Board {
public:
    explicit CoreBoard(std::uint32_t boot_delay_ms = 500);

    void set_output(Output output) override { output_ = std::move(output); }
    void reset(fw_reset_cause cause, std::uint32_t now_ms) override;
    void receive(std::string_view bytes, std::uint32_t now_ms) override;
    void advance_to(std::uint32_t now_ms) override;
    void ir_sample(double volts, std::uint16_t raw, std::uint32_t now_ms) override;
    std::array<double, 6> pulses_us() const override { return pulses_us_; }
    bool real_time_only() const override { return false; }
    std::uint32_t uart_baud() const override { return 115'200; }
    bool times_its_uart() const override { return false; }


private:
    static void hal_write(void* ctx, const char* data, std::uint16_t len);
    static void hal_set_pulse(void* ctx, std::uint8_t ch, std::uint16_t half_us);
    static std::uint8_t hal_eeprom_read(void* ctx, std::uint16_t addr);
    static void hal_eeprom_write(void* ctx, std::uint16_t addr, std::uint8_t value);
    static std::uint16_t hal_release_held(void* ctx, std::uint8_t ch);
    void boot(std::uint32_t now_ms);

    std::uint32_t boot_delay_ms_;
    std::unique_ptr<std::max_align_t[]> storage_;
    fw_core* core_;
    fw_hal hal_{};
    Output output_;
    std::vector<std::uint8_t> eeprom_ = std::vector<std::uint8_t>(1024, 0xFF);  // ATmega328P: 1 KiB
    std::array<double, 6> pulses_us_{};
    std::array<bool, 6> held_{};  // from "!!" until fw_estop takes the channel over
    std::uint8_t rt_previous_ = 0;
    fw_reset_cause cause_ = FW_RESET_POWER;
    bool running_ = false;
    std::uint32_t boot_at_ms_ = 0;
    std::uint32_t next_frame_ms_ = 0;
};

}  // namespace armd::sim
