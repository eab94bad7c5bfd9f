#include "sim/core_board.hpp"

namespace armd::sim {

CoreBoard::CoreBoard(std::uint32_t boot_delay_ms)
    : boot_delay_ms_(boot_delay_ms),
      storage_(new std::max_align_t[fw_core_size() / sizeof(std::max_align_t) + 1]),
      core_(reinterpret_cast<fw_core*>(storage_.get())) {
    hal_ = {this, &hal_write, &hal_set_pulse, &hal_eeprom_read, &hal_eeprom_write, &hal_release_held};
    reset(FW_RESET_POWER, 0);
}

void CoreBoard::hal_write(void* ctx, const char* data, std::uint16_t len) {
    auto* self = static_cast<CoreBoard*>(ctx);
    if (self->output_) self->output_({data, len});
}

void CoreBoard::hal_set_pulse(void* ctx, std::uint8_t ch, std::uint16_t half_us) {
    auto* self = static_cast<CoreBoard*>(ctx);
    if (ch < self->pulses_us_.size() && !self->held_[ch]) self->pulses_us_[ch] = half_us / 2.0;
}

std::uint16_t CoreBoard::hal_release_held(void* ctx, std::uint8_t ch) {
    auto* self = static_cast<CoreBoard*>(ctx);
    if (ch >= self->pulses_us_.size()) return 0;
    self->held_[ch] = false;
    return static_cast<std::uint16_t>(self->pulses_us_[ch] * 2);
}

std::uint8_t CoreBoard::hal_eeprom_read(void* ctx, std::uint16_t addr) {
    auto* self = static_cast<CoreBoard*>(ctx);
    return addr < self->eeprom_.size() ? self->eeprom_[addr] : 0xFF;
}

void CoreBoard::hal_eeprom_write(void* ctx, std::uint16_t addr, std::uint8_t value) {
    auto* self = static_cast<CoreBoard*>(ctx);
    if (addr < self->eeprom_.size()) self->eeprom_[addr] = value;
}

void CoreBoard::reset(fw_reset_cause cause, std::uint32_t now_ms) {
    // In reset and in the bootloader the servo pins are inputs: no pulses, every servo limp.
    pulses_us_ = {};
    held_ = {};
    rt_previous_ = 0;
    running_ = false;
    cause_ = cause;
    boot_at_ms_ = now_ms + boot_delay_ms_;
}

void CoreBoard::boot(std::uint32_t now_ms) {
    running_ = true;
    fw_init(core_, &hal_, cause_, now_ms);
    next_frame_ms_ = now_ms + FW_FRAME_MS;
}

void CoreBoard::receive(std::string_view bytes, std::uint32_t now_ms) {
    advance_to(now_ms);
    if (!running_) return;
    for (const char c : bytes) {
        const auto byte = static_cast<std::uint8_t>(c);
        if (fw_rt_estop(&rt_previous_, byte)) {
            held_.fill(true);
            fw_estop(core_);
        }
        fw_rx(core_, byte, now_ms);
    }
}

void CoreBoard::advance_to(std::uint32_t now_ms) {
    if (!running_ && now_ms >= boot_at_ms_) boot(boot_at_ms_);
    while (running_ && next_frame_ms_ <= now_ms) {
        fw_frame(core_, next_frame_ms_);
        next_frame_ms_ += FW_FRAME_MS;
    }
}

void CoreBoard::ir_sample(double, std::uint16_t raw, std::uint32_t now_ms) {
    advance_to(now_ms);
    if (running_) fw_ir_sample(core_, raw, now_ms);
}

}  // namespace armd::sim
