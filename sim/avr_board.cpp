#include "sim/avr_board.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

extern "C" {
#include <avr_adc.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_hex.h>
}

namespace armd::sim {
namespace {

constexpr std::uint32_t kClockHz = 16'000'000;
constexpr std::uint64_t kCyclesPerMs = kClockHz / 1000;
// USART0's registers in data space (ATmega328P datasheet, register summary).
constexpr std::uint16_t kUcsr0a = 0xC0;
constexpr std::uint16_t kUbrr0l = 0xC4;
constexpr std::uint16_t kUbrr0h = 0xC5;
constexpr std::uint8_t kU2x0 = 1 << 1;
constexpr std::uint16_t kMcusr = 0x54;

// The reset flag the chip sets in MCUSR for each cause, which the firmware's banner reports.
std::uint8_t mcusr_flag(fw_reset_cause cause) {
    switch (cause) {
    case FW_RESET_POWER: return 1 << 0;     // PORF
    case FW_RESET_EXTERNAL: return 1 << 1;  // EXTRF
    case FW_RESET_BROWNOUT: return 1 << 2;  // BORF
    case FW_RESET_WATCHDOG: return 1 << 3;  // WDRF
    default: return 0;
    }
}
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

AvrBoard::AvrBoard(const AvrImage& image, std::uint32_t boot_delay_ms)
    : boot_delay_ms_(boot_delay_ms), boot_at_ms_(boot_delay_ms) {
    if (!image.elf && !image.bootloader) throw std::runtime_error("a simavr board needs a program or a bootloader");
    avr_global_logger_set(&log_to_stderr);
    avr_ = avr_make_mcu_by_name("atmega328p");
    if (!avr_) throw std::runtime_error("simavr has no atmega328p");
    avr_init(avr_);
    if (image.elf) {
        elf_firmware_t firmware{};
        if (elf_read_firmware(image.elf->c_str(), &firmware) != 0) {
            throw std::runtime_error(image.elf->string() + ": cannot read firmware");
        }
        avr_load_firmware(avr_, &firmware);
    }
    if (image.bootloader) load_bootloader(*image.bootloader);
    avr_->frequency = kClockHz;
    avr_->vcc = avr_->avcc = avr_->aref = 5000;
    // No console echo of the UART and no sleeping in simavr while a program polls it: the
    // bootloader counts polls to time out, and a sleep per poll would stretch that a thousandfold.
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

// BOOTRST programmed: the reset vector is the bootloader's lowest address (0x7800 for the
// BotBoarduino's 2 KB boot section), and code runs to the end of flash.
void AvrBoard::load_bootloader(const std::filesystem::path& hex) {
    ihex_chunk_p chunks = nullptr;
    const int count = read_ihex_chunks(hex.c_str(), &chunks);
    if (count <= 0) throw std::runtime_error(hex.string() + ": not an Intel HEX file");
    std::uint32_t lowest = avr_->flashend + 1;
    for (int i = 0; i < count; ++i) {
        const ihex_chunk_t& chunk = chunks[i];
        if (chunk.baseaddr + chunk.size > avr_->flashend + 1) {
            free_ihex_chunks(chunks);
            throw std::runtime_error(hex.string() + ": does not fit the ATmega328P's 32 KB of flash");
        }
        std::copy_n(chunk.data, chunk.size, avr_->flash + chunk.baseaddr);
        lowest = std::min(lowest, chunk.baseaddr);
    }
    free_ihex_chunks(chunks);
    avr_->reset_pc = avr_->pc = lowest;
    avr_->codeend = avr_->flashend;
    avr_->data[kMcusr] = mcusr_flag(FW_RESET_POWER);
    has_bootloader_ = true;
    booting_ = false;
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

void AvrBoard::reset(fw_reset_cause cause, std::uint32_t now_ms) {
    advance_to(now_ms);
    cause_ = cause;
    if (has_bootloader_) {
        rx_.clear();
        for (auto& pin : pins_) pin.rise_cycle = pin.last_pulse_cycle = 0;
        boot_at_ms_ = now_ms;
        start_program();
        return;
    }
    // In reset and in the bootloader the servo pins are inputs: no pulses, every servo limp.
    booting_ = true;
    boot_at_ms_ = now_ms + boot_delay_ms_;
    rx_.clear();
    for (auto& pin : pins_) pin.rise_cycle = pin.last_pulse_cycle = 0;
}

void AvrBoard::start_program() {
    avr_reset(avr_);
    // A reset while the program sleeps would otherwise leave the new start asleep.
    avr_->state = cpu_Running;
    avr_->data[kMcusr] = mcusr_flag(cause_);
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
    next_rx_cycle_ = avr_->cycle + 10ULL * kClockHz / uart_baud();  // a start, 8 data and a stop bit
}

// The rate USART0 really runs at: 16 MHz / (16 or 8 with U2X0) / (UBRR0 + 1), 2 % above
// 57,600 and 115,200 on a 16 MHz crystal.
std::uint32_t AvrBoard::uart_baud() const {
    const std::uint32_t ubrr = (static_cast<std::uint32_t>(avr_->data[kUbrr0h] & 0x0F) << 8) | avr_->data[kUbrr0l];
    const std::uint32_t divisor = (avr_->data[kUcsr0a] & kU2x0) ? 8 : 16;
    return kClockHz / (divisor * (ubrr + 1));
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
            avr_->state = cpu_Running;
        }
    }
}

void AvrBoard::ir_sample(double volts, std::uint16_t, std::uint32_t now_ms) {
    advance_to(now_ms);
    avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0), static_cast<std::uint32_t>(volts * 1000.0));
}

}  // namespace armd::sim
