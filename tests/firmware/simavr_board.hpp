// The real armfw.elf in simavr (ATmega328P, 16 MHz): bytes in and out of USART0, every edge of
// the six servo pins with its cycle, the ADC input on A0, resets and a forced hang. EEPROM
// writes take the chip's 3.4 ms.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

struct avr_t;
struct avr_irq_t;

class SimBoard {
public:
    static constexpr uint64_t kHz = 16000000;
    static constexpr uint64_t cycles_per_us = kHz / 1000000;
    static constexpr uint64_t cycles_per_ms = kHz / 1000;

    struct Pulse {
        uint64_t rise;  // cycle
        uint64_t width; // cycles
    };

    explicit SimBoard(const std::string &elf_path);
    ~SimBoard();
    SimBoard(const SimBoard &) = delete;
    SimBoard &operator=(const SimBoard &) = delete;

    uint64_t now() const;
    void run_ms(uint64_t ms);
    // Runs until pred() holds or the deadline (simulated ms from now) passes; returns pred().
    bool run_until(const std::function<bool()> &pred, uint64_t deadline_ms);

    // Queues bytes for the UART; they go in as fast as the line allows.
    void send(const std::string &bytes);
    void send_line(const std::string &line) { send(line + "\r"); }
    bool sent_all() const { return to_send_.empty(); }
    uint64_t last_byte_sent_at() const { return last_byte_sent_at_; }
    // Whether the UART has received every byte sent, and when the last one's stop bit ended
    // (its receive interrupt became pending).
    bool received_all() const { return sent_all() && rx_complete_.size() == bytes_sent_; }
    uint64_t last_stop_bit_at() const { return rx_complete_.empty() ? 0 : rx_complete_.back(); }
    // Waits for the next line (CRC-checked, CRC stripped) for which pred holds; skips others.
    std::optional<std::string> wait_line(const std::function<bool(const std::string &)> &pred,
                                         uint64_t deadline_ms = 1000);
    std::optional<std::string> wait_prefix(const std::string &prefix, uint64_t deadline_ms = 1000);
    // Sends a line and waits for its ok/error reply.
    std::string command(const std::string &line, uint64_t deadline_ms = 1000);
    int bad_crc_lines() const { return bad_crc_lines_; }

    const std::vector<Pulse> &pulses(int ch) const { return pulses_.at(ch); }
    bool pin_high(int ch) const { return high_since_.at(ch).has_value(); }
    void clear_pulses();

    void set_a0_mv(uint32_t mv);
    uint8_t io(uint16_t data_addr) const;
    // The first cycle from now on at which the firmware's RAM variable `symbol` (its first byte)
    // is nonzero: the harness checks after every instruction.
    void watch_nonzero(const std::string &symbol);
    std::optional<uint64_t> nonzero_at() const { return nonzero_at_; }

    void power_on_reset();
    void external_reset();
    // Jumps the CPU to _exit (cli; rjmp .), as a firmware stuck with interrupts off would be.
    void hang();

private:
    static void on_uart_out(avr_irq_t *irq, uint32_t value, void *param);
    static void on_xon(avr_irq_t *irq, uint32_t value, void *param);
    static void on_xoff(avr_irq_t *irq, uint32_t value, void *param);
    static void on_pin(avr_irq_t *irq, uint32_t value, void *param);
    static void on_rx_pending(avr_irq_t *irq, uint32_t value, void *param);
    static void on_eeprom_write(avr_irq_t *irq, uint32_t value, void *param);
    void step();
    void reset_with_flag(int which);

    avr_t *avr_ = nullptr;
    uint32_t exit_pc_ = 0;
    std::deque<char> to_send_;
    bool xoff_ = false;
    uint64_t last_byte_sent_at_ = 0;
    size_t bytes_sent_ = 0;
    std::vector<uint64_t> rx_complete_;
    std::vector<std::pair<std::string, uint16_t>> symbols_;  // RAM objects: name, data address
    std::optional<uint16_t> watched_;
    std::optional<uint64_t> nonzero_at_;
    uint64_t eeprom_busy_until_ = 0;
    std::string received_;
    std::deque<std::string> lines_;
    int bad_crc_lines_ = 0;
    uint32_t a0_mv_ = 0;
    struct PinWatch {
        SimBoard *board;
        int ch;
    };
    std::array<PinWatch, 6> watches_{};
    std::array<std::vector<Pulse>, 6> pulses_;
    std::array<std::optional<uint64_t>, 6> high_since_;
};
