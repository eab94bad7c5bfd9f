// The firmware core fed hostile bytes exactly as the UART hands them over. Besides what ASan and
// UBSan catch, the fake board checks the promises of docs/protocol.md that keep the arm safe:
// every line the core writes carries a valid CRC, every non-empty host line is answered exactly
// once, no pulse leaves 500..2500 µs, and EEPROM writes stay inside the settings record.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>
#include <vector>

extern "C" {
#include "crc16.h"
#include "fw_core.h"
}

namespace {

// Half-microseconds, as set_pulse receives them.
constexpr uint16_t kMinPulse = 2 * 500;
constexpr uint16_t kMaxPulse = 2 * 2500;
// After the input, let moves finish (or the watchdog fire) for this many 20 ms frames.
constexpr int kSettleFrames = 250;

[[noreturn]] void fail(const char *what, const std::string &detail)
{
    std::fprintf(stderr, "fw_line_fuzzer: %s: \"%s\"\n", what, detail.c_str());
    std::abort();
}

struct FakeBoard {
    std::string pending;  // written bytes not yet ended by CR LF
    long replies = 0;     // "ok..." and "error:..." lines so far
    uint8_t eeprom[FW_EEPROM_BYTES];
    uint16_t pulse[FW_CHANNELS] = {};

    static FakeBoard &of(void *ctx) { return *static_cast<FakeBoard *>(ctx); }

    static void write(void *ctx, const char *data, uint16_t len)
    {
        FakeBoard &board = of(ctx);
        board.pending.append(data, len);
        std::size_t end;
        while ((end = board.pending.find("\r\n")) != std::string::npos) {
            board.check_line(board.pending.substr(0, end));
            board.pending.erase(0, end + 2);
        }
    }

    static void set_pulse(void *ctx, uint8_t ch, uint16_t half_us)
    {
        if (ch >= FW_CHANNELS)
            fail("pulse on a channel that does not exist", std::to_string(ch));
        if (half_us != 0 && (half_us < kMinPulse || half_us > kMaxPulse))
            fail("pulse outside 500..2500 us", std::to_string(half_us / 2));
        of(ctx).pulse[ch] = half_us;
    }

    // The stop is fed from the loop below, byte by byte, so nothing is held in between.
    static uint16_t release_held(void *ctx, uint8_t ch) { return of(ctx).pulse[ch]; }

    static uint8_t eeprom_read(void *ctx, uint16_t addr)
    {
        if (addr >= FW_EEPROM_BYTES)
            fail("EEPROM read outside the settings record", std::to_string(addr));
        return of(ctx).eeprom[addr];
    }

    static void eeprom_write(void *ctx, uint16_t addr, uint8_t value)
    {
        if (addr >= FW_EEPROM_BYTES)
            fail("EEPROM write outside the settings record", std::to_string(addr));
        of(ctx).eeprom[addr] = value;
    }

    void check_line(const std::string &line)
    {
        for (char ch : line)
            if (ch < 0x20 || ch > 0x7E)
                fail("unprintable byte in an output line", line);
        const std::size_t star = line.size() >= 5 ? line.size() - 5 : std::string::npos;
        if (star == std::string::npos || line[star] != '*')
            fail("output line without a CRC", line);
        char expected[5];
        std::snprintf(expected, sizeof expected, "%04X",
                      crc16(reinterpret_cast<const uint8_t *>(line.data()),
                            static_cast<uint16_t>(star)));
        if (line.compare(star + 1, 4, expected) != 0)
            fail("output line with a wrong CRC", line);
        if (line.starts_with("ok") || line.starts_with("error:"))
            ++replies;
    }
};

bool ends_line(uint8_t byte) { return byte == '\r' || byte == '\n'; }
// The real-time bytes act at once and are no part of a line (docs/protocol.md).
bool realtime(uint8_t byte) { return byte == '!' || byte == '?' || byte == 0x18; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    FakeBoard board;
    std::fill(std::begin(board.eeprom), std::end(board.eeprom), 0xFF);  // a fresh board
    std::vector<unsigned char> storage(fw_core_size());
    auto *core = reinterpret_cast<fw_core *>(storage.data());
    const fw_hal hal{&board, FakeBoard::write, FakeBoard::set_pulse, FakeBoard::eeprom_read,
                     FakeBoard::eeprom_write, FakeBoard::release_held};
    uint32_t now = 0;
    fw_init(core, &hal, FW_RESET_POWER, now);
    uint8_t rt_previous = 0;

    // Our own model of line assembly, only to know how many replies to expect.
    bool line_open = false;
    long lines = 0;
    for (std::size_t i = 0; i < size; i++) {
        const uint8_t byte = data[i];
        if (fw_rt_estop(&rt_previous, byte))
            fw_estop(core);
        fw_rx(core, byte, now);
        if (byte == 0x18) {
            line_open = false;
        } else if (ends_line(byte)) {
            lines += line_open;
            line_open = false;
            if (board.replies != lines)
                fail("a host line was not answered exactly once",
                     std::string(reinterpret_cast<const char *>(data), i + 1));
            // One servo frame per line, so moves run while later lines arrive.
            now += FW_FRAME_MS;
            fw_frame(core, now);
            fw_ir_sample(core, static_cast<uint16_t>(now % 1024), now);
        } else if (!realtime(byte)) {
            line_open = true;
        }
    }
    for (int frame = 0; frame < kSettleFrames; frame++) {
        now += FW_FRAME_MS;
        fw_frame(core, now);
    }
    return 0;
}
