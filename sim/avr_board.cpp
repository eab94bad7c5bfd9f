#include "sim/avr_board.hpp"

#include <cstdarg>
#include <cstdio>
#include <stdexcept>

extern "C" {
#include <avr_adc.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
}

namespace armd::sim {
namespace {

constexpr std::uint32_t kClockHz = 16'000'000;
constexpr std::uint64_t kCyclesPerByte = kClockHz / 11'520;  // 10 bits per byte at 115,200 baud
constexpr std::uint64_t kCyclesPerMs = kClockHz / 1000;
// A servo whose pin has been quiet for three frames gets no pulse.
constexpr std::uint64_t kPulseLostCycles = 60 * kCyclesPerMs;

// Servo channels in order (docs/protocol.md: 4 = gripper on D11, 5 = wrist rotate on D12), as
// BotBoarduino pins on the AVR's ports: D2-D4 are PD2-PD4, D10-D12 are PB2-PB4.
struct PinSpec {
    char port;
    int bit;
};
constexpr std::array<PinSpec, 6> kServoPins = {{{'D', 2}, {'D', 3}, {'D', 4}, {'B', 2}, {'B', 3}, {'B', 4}}};

// simavr logs to stdout, which is armsim's channel for JSON: its messages go to stderr, and only
// warnings and errors.
void log_to_stderr(avr_t*, const int level, const char* format, va_list args) {
    if (level <= LOG_WARNING) std::vfprintf(stderr, format, args);
}

}  // namespace

AvrBoard::AvrBoard(const std::filesystem::path& elf, std::uint32_t boot_delay_ms)
    : boot_delay_ms_(boot_delay_ms), boot_at_ms_(boot_delay_ms) {
    avr_global_logger_set(&log_to_stderr);
    elf_firmware_t firmware{};
    if (elf_read_firmware(elf.c_str(), &firmware) != 0) throw std::runtime_error(elf.string() + ": cannot read firmware");
    avr_ = avr_make_mcu_by_name("atmega328p");
    if (!avr_) throw std::runtime_error("simavr has no atmega328p");
    avr_init(avr_);
    avr_load_firmware(avr_, &firmware);
    avr_->frequency = kClockHz;
    avr_->vcc = avr_->avcc = avr_->aref = 5000;
    // No console echo of the UART and no sleeping in simavr while the firmware polls it.
    std::uint32_t flags = 0;
    avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
    avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), &on_uart_byte, this);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON), &on_uart_xon, this);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF), &on_uart_xoff, this);
    for (std::size_t ch = 0; ch < kServoPins.size(); ++ch) {
        pins_[ch].board = this;
        pins_[ch].channel = static_cast<int>(ch);
        avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(kServoPins[ch].port), kServoPins[ch].bit),
                                &on_pin, &pins_[ch]);
    }
}

AvrBoard::~AvrBoard() { avr_terminate(avr_); }

void AvrBoard::on_uart_byte(avr_irq_t*, std::uint32_t value, void* param) {
    auto* self = static_cast<AvrBoard*>(param);
    const char c = static_cast<char>(value);
    if (self->output_) self->output_({&c, 1});
}

void AvrBoard::on_uart_xon(avr_irq_t*, std::uint32_t, void* param) { static_cast<AvrBoard*>(param)->rx_ready_ = true; }
void AvrBoard::on_uart_xoff(avr_irq_t*, std::uint32_t, void* param) { static_cast<AvrBoard*>(param)->rx_ready_ = false; }

void AvrBoard::on_pin(avr_irq_t*, std::uint32_t value, void* param) {
    auto* pin = static_cast<PinWatch*>(param);
    const std::uint64_t now = pin->board->avr_->cycle;
    if (value) {
        pin->rise_cycle = now;
    } else if (pin->rise_cycle != 0) {
        pin->pulse_us = static_cast<double>(now - pin->rise_cycle) * 1e6 / kClockHz;
        pin->last_pulse_cycle = now;
    }
}

std::array<double, 6> AvrBoard::pulses_us() const {
    std::array<double, 6> pulses{};
    for (std::size_t ch = 0; ch < pins_.size(); ++ch) {
        const bool fresh = pins_[ch].last_pulse_cycle != 0 && avr_->cycle - pins_[ch].last_pulse_cycle < kPulseLostCycles;
        pulses[ch] = fresh ? pins_[ch].pulse_us : 0.0;
    }
    return pulses;
}

void AvrBoard::reset(fw_reset_cause, std::uint32_t now_ms) {
    advance_to(now_ms);
    // In reset and in the bootloader the servo pins are inputs: no pulses, every servo limp.
    booting_ = true;
    boot_at_ms_ = now_ms + boot_delay_ms_;
    rx_.clear();
    for (auto& pin : pins_) pin.rise_cycle = pin.last_pulse_cycle = 0;
}

void AvrBoard::start_program() {
    avr_reset(avr_);
    // Whether or not simavr restarts its cycle count, board time boot_at_ms_ is this cycle.
    cycle_offset_ = static_cast<std::int64_t>(avr_->cycle) - static_cast<std::int64_t>(boot_at_ms_ * kCyclesPerMs);
    next_rx_cycle_ = 0;
    booting_ = false;
}

void AvrBoard::receive(std::string_view bytes, std::uint32_t now_ms) {
    advance_to(now_ms);
    if (!booting_) rx_.insert(rx_.end(), bytes.begin(), bytes.end());
}

void AvrBoard::feed_uart() {
    if (rx_.empty() || !rx_ready_ || avr_->cycle < next_rx_cycle_) return;
    avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT), rx_.front());
    rx_.pop_front();
    next_rx_cycle_ = avr_->cycle + kCyclesPerByte;
}

void AvrBoard::advance_to(std::uint32_t now_ms) {
    if (booting_ && now_ms < boot_at_ms_) return;
    if (booting_) start_program();
    const auto target = static_cast<std::uint64_t>(cycle_offset_ + static_cast<std::int64_t>(now_ms * kCyclesPerMs));
    while (avr_->cycle < target) {
        feed_uart();
        const int state = avr_run(avr_);
        if (state == cpu_Done || state == cpu_Crashed) {
            // The watchdog fired or the program stopped: the chip restarts, as the real one does.
            avr_reset(avr_);
        }
    }
}

void AvrBoard::ir_sample(double volts, std::uint16_t, std::uint32_t now_ms) {
    advance_to(now_ms);
    avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0), static_cast<std::uint32_t>(volts * 1000.0));
}

}  // namespace armd::sim
