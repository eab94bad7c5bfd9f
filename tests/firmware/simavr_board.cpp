#include "simavr_board.hpp"

#include <cstring>
#include <stdexcept>

extern "C" {
#include <simavr/avr_adc.h>
#include <simavr/avr_ioport.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
#include <simavr/sim_interrupts.h>
#include <simavr/sim_io.h>

#include "crc16.h"
}

namespace {

// ATmega328P data-space address of MCUSR and its reset flags.
constexpr uint16_t kMcusr = 0x54;
constexpr int kPorf = 0;
constexpr int kExtrf = 1;
// USART0 receive complete on the ATmega328P.
constexpr uint8_t kUsartRxVector = 18;
// EECR's data-space address, its EEPE bit, and the chip's EEPROM write time (datasheet: 3.3 ms;
// avr-libc's figure 3.4 ms): simavr 1.6 writes at once and clears EEPE, so the harness holds
// EEPE set for that long, and a program that waits for it waits as on the chip.
constexpr uint16_t kEecr = 0x3F;
constexpr int kEepe = 1;
constexpr uint64_t kEepromWriteCycles = 3400 * SimBoard::cycles_per_us;
// simavr puts data space at 0x800000 in the ELF's addresses.
constexpr uint32_t kDataSpace = 0x800000;

struct PinRef {
    char port;
    int bit;
};
// D2, D3, D4, D10, D11, D12: the firmware's pin map, restated independently.
constexpr std::array<PinRef, 6> kServoPins = {
    {{'D', 2}, {'D', 3}, {'D', 4}, {'B', 2}, {'B', 3}, {'B', 4}}};

}  // namespace

SimBoard::SimBoard(const std::string &elf_path)
{
    elf_firmware_t fw;
    std::memset(&fw, 0, sizeof fw);
    if (elf_read_firmware(elf_path.c_str(), &fw) != 0)
        throw std::runtime_error("cannot read " + elf_path);
    for (uint32_t i = 0; i < fw.symbolcount; i++) {
        if (std::strcmp(fw.symbol[i]->symbol, "_exit") == 0)
            exit_pc_ = fw.symbol[i]->addr;
        if (fw.symbol[i]->addr >= kDataSpace)
            symbols_.emplace_back(fw.symbol[i]->symbol,
                                  static_cast<uint16_t>(fw.symbol[i]->addr - kDataSpace));
    }
    if (!exit_pc_)
        throw std::runtime_error("no _exit in " + elf_path);
    std::strcpy(fw.mmcu, "atmega328p");
    fw.frequency = kHz;
    fw.vcc = fw.avcc = fw.aref = 5000;
    avr_ = avr_make_mcu_by_name(fw.mmcu);
    if (!avr_)
        throw std::runtime_error("simavr has no atmega328p");
    avr_init(avr_);
    avr_load_firmware(avr_, &fw);

    uint32_t flags = 0;
    avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~AVR_UART_FLAG_STDIO;  // the harness reads the lines itself
    avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                            on_uart_out, this);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON),
                            on_xon, this);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF),
                            on_xoff, this);
    avr_irq_register_notify(avr_get_interrupt_irq(avr_, kUsartRxVector), on_rx_pending, this);
    avr_irq_register_notify(avr_iomem_getirq(avr_, kEecr, nullptr, kEepe), on_eeprom_write, this);
    for (int ch = 0; ch < 6; ch++) {
        watches_[ch] = {this, ch};
        avr_irq_register_notify(
            avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(kServoPins[ch].port), kServoPins[ch].bit),
            on_pin, &watches_[ch]);
    }
    power_on_reset();
}

SimBoard::~SimBoard()
{
    avr_terminate(avr_);
    std::free(avr_);
}

uint64_t SimBoard::now() const
{
    return avr_->cycle;
}

void SimBoard::step()
{
    if (!to_send_.empty() && !xoff_) {
        uint8_t byte = static_cast<uint8_t>(to_send_.front());
        to_send_.pop_front();
        last_byte_sent_at_ = avr_->cycle;
        bytes_sent_++;
        avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT), byte);
    }
    int state = avr_run(avr_);
    if (state == cpu_Done || state == cpu_Crashed)
        throw std::runtime_error("simulated CPU stopped");
    if (eeprom_busy_until_) {
        const bool busy = avr_->cycle < eeprom_busy_until_;
        avr_->data[kEecr] = static_cast<uint8_t>(busy ? avr_->data[kEecr] | 1u << kEepe
                                                      : avr_->data[kEecr] & ~(1u << kEepe));
        if (!busy)
            eeprom_busy_until_ = 0;
    }
    if (watched_ && !nonzero_at_ && avr_->data[*watched_])
        nonzero_at_ = avr_->cycle;
}

void SimBoard::run_ms(uint64_t ms)
{
    uint64_t end = avr_->cycle + ms * cycles_per_ms;
    while (avr_->cycle < end)
        step();
}

bool SimBoard::run_until(const std::function<bool()> &pred, uint64_t deadline_ms)
{
    uint64_t end = avr_->cycle + deadline_ms * cycles_per_ms;
    while (!pred()) {
        if (avr_->cycle >= end)
            return false;
        // Edges are stamped by callbacks, so checking pred every few instructions loses nothing.
        for (int i = 0; i < 32; i++)
            step();
    }
    return true;
}

void SimBoard::send(const std::string &bytes)
{
    to_send_.insert(to_send_.end(), bytes.begin(), bytes.end());
}

std::optional<std::string>
SimBoard::wait_line(const std::function<bool(const std::string &)> &pred, uint64_t deadline_ms)
{
    std::optional<std::string> found;
    run_until(
        [&] {
            while (!found && !lines_.empty()) {
                if (pred(lines_.front()))
                    found = lines_.front();
                lines_.pop_front();
            }
            return found.has_value();
        },
        deadline_ms);
    return found;
}

std::optional<std::string> SimBoard::wait_prefix(const std::string &prefix, uint64_t deadline_ms)
{
    return wait_line([&](const std::string &l) { return l.rfind(prefix, 0) == 0; }, deadline_ms);
}

std::string SimBoard::command(const std::string &line, uint64_t deadline_ms)
{
    send_line(line);
    auto reply = wait_line(
        [](const std::string &l) { return l.rfind("ok", 0) == 0 || l.rfind("error:", 0) == 0; },
        deadline_ms);
    return reply.value_or("(no reply)");
}

void SimBoard::clear_pulses()
{
    for (auto &p : pulses_)
        p.clear();
}

void SimBoard::set_a0_mv(uint32_t mv)
{
    avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0), mv);
}

uint8_t SimBoard::io(uint16_t data_addr) const
{
    return avr_->data[data_addr];
}

void SimBoard::watch_nonzero(const std::string &symbol)
{
    for (const auto &[name, addr] : symbols_)
        if (name == symbol)
            watched_ = addr;
    if (!watched_)
        throw std::runtime_error("no RAM symbol " + symbol);
    nonzero_at_.reset();
}

void SimBoard::reset_with_flag(int which)
{
    avr_reset(avr_);
    avr_->data[kMcusr] = static_cast<uint8_t>(1u << which);
    received_.clear();
    high_since_.fill(std::nullopt);
}

void SimBoard::power_on_reset()
{
    reset_with_flag(kPorf);
}

void SimBoard::external_reset()
{
    reset_with_flag(kExtrf);
}

void SimBoard::hang()
{
    avr_->pc = exit_pc_;
}

void SimBoard::on_uart_out(avr_irq_t *, uint32_t value, void *param)
{
    auto *b = static_cast<SimBoard *>(param);
    b->received_.push_back(static_cast<char>(value));
    size_t n = b->received_.size();
    if (n < 2 || b->received_[n - 2] != '\r' || b->received_[n - 1] != '\n')
        return;
    std::string line = b->received_.substr(0, n - 2);
    b->received_.clear();
    size_t star = line.rfind('*');
    if (star == std::string::npos || star + 5 != line.size()) {
        b->bad_crc_lines_++;
        return;
    }
    uint16_t crc = crc16(reinterpret_cast<const uint8_t *>(line.data()),
                         static_cast<uint16_t>(star));
    if (std::stoul(line.substr(star + 1), nullptr, 16) != crc) {
        b->bad_crc_lines_++;
        return;
    }
    b->lines_.push_back(line.substr(0, star));
}

void SimBoard::on_xon(avr_irq_t *, uint32_t, void *param)
{
    static_cast<SimBoard *>(param)->xoff_ = false;
}

void SimBoard::on_xoff(avr_irq_t *, uint32_t, void *param)
{
    static_cast<SimBoard *>(param)->xoff_ = true;
}

void SimBoard::on_rx_pending(avr_irq_t *, uint32_t value, void *param)
{
    auto *b = static_cast<SimBoard *>(param);
    if (value)
        b->rx_complete_.push_back(b->avr_->cycle);
}

void SimBoard::on_eeprom_write(avr_irq_t *, uint32_t value, void *param)
{
    auto *b = static_cast<SimBoard *>(param);
    if (value && !b->eeprom_busy_until_)
        b->eeprom_busy_until_ = b->avr_->cycle + kEepromWriteCycles;
}

void SimBoard::on_pin(avr_irq_t *, uint32_t value, void *param)
{
    auto *w = static_cast<PinWatch *>(param);
    SimBoard *b = w->board;
    auto &since = b->high_since_[w->ch];
    if (value && !since) {
        since = b->avr_->cycle;
    } else if (!value && since) {
        b->pulses_[w->ch].push_back({*since, b->avr_->cycle - *since});
        since.reset();
    }
}
