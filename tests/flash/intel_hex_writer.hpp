#pragma once
// Intel HEX text from bytes, for images the tests make up (16 data bytes a record, as
// avr-objcopy writes them).
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace armd::flash::testing {

inline std::string hex_record(std::uint8_t type, std::uint16_t address, const std::vector<std::uint8_t>& data) {
    std::vector<std::uint8_t> raw = {static_cast<std::uint8_t>(data.size()), static_cast<std::uint8_t>(address >> 8),
                                     static_cast<std::uint8_t>(address), type};
    raw.insert(raw.end(), data.begin(), data.end());
    std::uint8_t sum = 0;
    for (const auto b : raw) sum = static_cast<std::uint8_t>(sum + b);
    raw.push_back(static_cast<std::uint8_t>(-sum));
    std::string line = ":";
    char digits[3];
    for (const auto b : raw) {
        std::snprintf(digits, sizeof digits, "%02X", b);
        line += digits;
    }
    return line + "\n";
}

inline std::string intel_hex(const std::vector<std::uint8_t>& bytes, std::uint32_t base = 0) {
    std::string text;
    std::uint32_t upper = 0;
    for (std::size_t at = 0; at < bytes.size(); at += 16) {
        const std::uint32_t address = base + static_cast<std::uint32_t>(at);
        if ((address >> 16) != upper) {
            upper = address >> 16;
            text += hex_record(0x04, 0, {static_cast<std::uint8_t>(upper >> 8), static_cast<std::uint8_t>(upper)});
        }
        const auto end = std::min(bytes.size(), at + 16);
        text += hex_record(0x00, static_cast<std::uint16_t>(address), {bytes.begin() + static_cast<std::ptrdiff_t>(at),
                                                                       bytes.begin() + static_cast<std::ptrdiff_t>(end)});
    }
    return text + hex_record(0x01, 0, {});
}

// A program for an ATmega328P as far as the checks can tell: 26 vectors, each `jmp 0x68`, and
// the banner at 200. `size` holds them (at least 256).
inline std::vector<std::uint8_t> avr_program(std::size_t size, const std::string& banner = "") {
    std::vector<std::uint8_t> bytes(std::max<std::size_t>(size, 200 + banner.size()), 0x00);
    for (std::size_t v = 0; v < 26; ++v) {
        bytes[v * 4] = 0x0C;
        bytes[v * 4 + 1] = 0x94;
        bytes[v * 4 + 2] = 0x34;
        bytes[v * 4 + 3] = 0x00;
    }
    std::copy(banner.begin(), banner.end(), bytes.begin() + 200);
    return bytes;
}

}  // namespace armd::flash::testing
