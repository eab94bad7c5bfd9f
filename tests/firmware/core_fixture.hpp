// A fake board for the portable core: captures output lines (checking every line's CRC),
// pulses, and a 64-byte EEPROM that outlives re-initialisation. Like the AVR's receive
// interrupt, it looks at every byte with fw_rt_estop before the core's fw_rx does, holds its
// outputs at a stop and hands them over in fw_estop.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

extern "C" {
#include "crc16.h"
#include "fw_core.h"
}

struct FakeBoard {
    std::string rx;  // bytes the core wrote, not yet split into lines
    std::array<uint16_t, FW_CHANNELS> pulse{};  // half-µs, as last set
    int set_pulse_calls = 0;
    bool held = false;        // from the stop's second '!' until fw_estop takes the channels
    bool estop_due = false;   // the interrupt saw "!!"; the main loop has not called fw_estop
    uint8_t rt_previous = 0;  // the interrupt's byte before
    std::array<uint8_t, FW_EEPROM_BYTES> eeprom;
    bool eeprom_broken = false;
    std::unique_ptr<void, decltype(&std::free)> storage{std::malloc(fw_core_size()), &std::free};
    uint32_t now = 0;

    FakeBoard() { eeprom.fill(0xFF); }

    fw_core *core() { return static_cast<fw_core *>(storage.get()); }

    void init(fw_reset_cause cause = FW_RESET_POWER)
    {
        fw_hal hal{this, write, set_pulse, eeprom_read, eeprom_write, release_held};
        fw_init(core(), &hal, cause, now);
    }

    // Sends bytes as they are, each through the interrupt and then the main loop; returns the
    // complete lines the core wrote meanwhile.
    std::vector<std::string> bytes(const std::string &data)
    {
        for (char ch : data) {
            interrupt(ch);
            if (std::exchange(estop_due, false))
                fw_estop(core());
            fw_rx(core(), static_cast<uint8_t>(ch), now);
        }
        return take();
    }

    // Only the receive interrupt's part, as when the main loop is busy.
    void interrupt(char ch)
    {
        if (fw_rt_estop(&rt_previous, static_cast<uint8_t>(ch))) {
            held = true;
            estop_due = true;
        }
    }

    // The main loop's part, later.
    std::vector<std::string> main_loop_estop()
    {
        if (std::exchange(estop_due, false))
            fw_estop(core());
        return take();
    }

    std::vector<std::string> send(const std::string &line) { return bytes(line + "\r"); }

    // The single reply to a line that prints nothing else.
    std::string reply(const std::string &line)
    {
        auto out = send(line);
        EXPECT_EQ(out.size(), 1u) << line;
        return out.empty() ? "" : out.back();
    }

    static std::string with_crc(const std::string &body)
    {
        char tail[8];
        std::snprintf(tail, sizeof tail, "*%04X",
                      crc16(reinterpret_cast<const uint8_t *>(body.data()),
                            static_cast<uint16_t>(body.size())));
        return body + tail;
    }

    // Advances time by whole frames, calling fw_frame for each.
    std::vector<std::string> frames(int n)
    {
        for (int i = 0; i < n; i++) {
            now += FW_FRAME_MS;
            fw_frame(core(), now);
        }
        return take();
    }

    std::vector<std::string> take()
    {
        std::vector<std::string> out;
        size_t end;
        while ((end = rx.find("\r\n")) != std::string::npos) {
            out.push_back(checked(rx.substr(0, end)));
            rx.erase(0, end + 2);
        }
        return out;
    }

    static std::string checked(const std::string &line)
    {
        size_t star = line.rfind('*');
        EXPECT_NE(star, std::string::npos) << line;
        if (star == std::string::npos)
            return line;
        std::string body = line.substr(0, star);
        EXPECT_EQ(with_crc(body), line);
        return body;
    }

    static void write(void *ctx, const char *data, uint16_t len)
    {
        static_cast<FakeBoard *>(ctx)->rx.append(data, len);
    }
    static void set_pulse(void *ctx, uint8_t ch, uint16_t half_us)
    {
        auto *b = static_cast<FakeBoard *>(ctx);
        EXPECT_LT(ch, FW_CHANNELS);
        if (!b->held)
            b->pulse.at(ch) = half_us;
        b->set_pulse_calls++;
    }
    static uint16_t release_held(void *ctx, uint8_t ch)
    {
        auto *b = static_cast<FakeBoard *>(ctx);
        b->held = false;
        return b->pulse.at(ch);
    }
    static uint8_t eeprom_read(void *ctx, uint16_t addr)
    {
        return static_cast<FakeBoard *>(ctx)->eeprom.at(addr);
    }
    static void eeprom_write(void *ctx, uint16_t addr, uint8_t value)
    {
        auto *b = static_cast<FakeBoard *>(ctx);
        if (!b->eeprom_broken)
            b->eeprom.at(addr) = value;
    }
};

class Core : public ::testing::Test {
protected:
    FakeBoard b;
    void SetUp() override
    {
        b.init();
        b.take();
    }
    // Status field after "<name>:" up to the next '|' or '>'.
    std::string status_field(const std::string &name)
    {
        auto out = b.bytes("?");
        EXPECT_EQ(out.size(), 1u);
        if (out.empty())
            return "";
        const std::string &s = out[0];
        if (name == "State")
            return s.substr(1, s.find('|') - 1);
        size_t at = s.find("|" + name + ":");
        if (at == std::string::npos)
            return "";
        at += name.size() + 2;
        return s.substr(at, s.find_first_of("|>", at) - at);
    }
};
