#include "flash/firmware_image.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

namespace armd::flash {
namespace {

constexpr std::size_t kVectors = 26;      // ATmega328P datasheet, "Reset and Interrupt Vectors"
constexpr std::uint16_t kJmpMask = 0xFE0E;  // JMP k: 1001 010k kkkk 110k
constexpr std::uint16_t kJmp = 0x940C;
constexpr std::string_view kBannerPrefix = "ARMFW ";

struct Record {
    std::uint8_t type = 0;
    std::uint16_t address = 0;
    std::vector<std::uint8_t> data;
};

Error bad_hex(std::size_t line, const std::string& why) {
    return make_error("bad_hex", "not an Intel HEX image: line " + std::to_string(line) + ": " + why);
}

std::optional<std::uint8_t> hex_byte(std::string_view text, std::size_t at) {
    std::uint8_t value = 0;
    if (at + 2 > text.size()) return std::nullopt;
    const auto [end, ec] = std::from_chars(text.data() + at, text.data() + at + 2, value, 16);
    if (ec != std::errc{} || end != text.data() + at + 2) return std::nullopt;
    return value;
}

Result<Record> parse_record(std::string_view line, std::size_t number) {
    if (line.empty() || line[0] != ':') return bad_hex(number, "a record starts with ':'");
    std::vector<std::uint8_t> raw;
    for (std::size_t at = 1; at < line.size(); at += 2) {
        const auto byte = hex_byte(line, at);
        if (!byte) return bad_hex(number, "'" + std::string(line.substr(at, 2)) + "' is not a hex byte");
        raw.push_back(*byte);
    }
    if (raw.size() < 5 || raw.size() != 5u + raw[0]) return bad_hex(number, "the length does not match the record");
    std::uint8_t sum = 0;
    for (const auto b : raw) sum = static_cast<std::uint8_t>(sum + b);
    if (sum != 0) return bad_hex(number, "bad checksum");
    Record record;
    record.address = static_cast<std::uint16_t>((raw[1] << 8) | raw[2]);
    record.type = raw[3];
    record.data.assign(raw.begin() + 4, raw.end() - 1);
    return record;
}

void place(std::vector<std::uint8_t>& bytes, std::uint32_t address, const std::vector<std::uint8_t>& data) {
    if (bytes.size() < address + data.size()) bytes.resize(address + data.size(), 0xFF);
    std::copy(data.begin(), data.end(), bytes.begin() + address);
}

Result<std::vector<std::uint8_t>> decode(std::string_view text) {
    std::vector<std::uint8_t> bytes;
    std::uint32_t base = 0;  // from type 02 (segment << 4) or 04 (upper 16 bits) records
    std::istringstream in{std::string(text)};
    std::string line;
    std::size_t number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        auto record = parse_record(line, number);
        if (!record) return record.error();
        switch (record->type) {
        case 0x00: {
            const std::uint32_t address = base + record->address;
            if (address + record->data.size() > 32 * 1024) {
                std::ostringstream at;
                at << std::hex << address;
                return make_error("wrong_mcu", "the image has data at 0x" + at.str() + ", beyond the ATmega328P's 32 KB of flash");
            }
            place(bytes, address, record->data);
            break;
        }
        case 0x01: return bytes;
        case 0x02:
        case 0x04:
            if (record->data.size() != 2) return bad_hex(number, "an address record holds 2 bytes");
            base = static_cast<std::uint32_t>((record->data[0] << 8) | record->data[1]) << (record->type == 0x02 ? 4 : 16);
            break;
        case 0x03:
        case 0x05: break;  // a start address: meaningless on an AVR, which starts at its reset vector
        default: return bad_hex(number, "unknown record type " + std::to_string(record->type));
        }
    }
    return bad_hex(number, "no end-of-file record (a truncated file?)");
}

bool vectors_are_jumps(const std::vector<std::uint8_t>& bytes) {
    if (bytes.size() < kVectors * 4) return false;
    for (std::size_t v = 0; v < kVectors; ++v) {
        const auto word = static_cast<std::uint16_t>(bytes[v * 4] | (bytes[v * 4 + 1] << 8));
        if ((word & kJmpMask) != kJmp) return false;
    }
    return true;
}

std::optional<std::string> banner_version(const std::vector<std::uint8_t>& bytes) {
    const auto at = std::search(bytes.begin(), bytes.end(), kBannerPrefix.begin(), kBannerPrefix.end());
    if (at == bytes.end()) return std::nullopt;
    const auto begin = at + static_cast<std::ptrdiff_t>(kBannerPrefix.size());
    const auto end = std::find_if(begin, bytes.end(), [](std::uint8_t c) { return c == ' ' || c == 0; });
    if (begin == end) return std::nullopt;
    return std::string(begin, end);
}

}  // namespace

Result<FirmwareImage> parse_firmware_image(std::string_view intel_hex) {
    auto bytes = decode(intel_hex);
    if (!bytes) return bytes.error();
    if (bytes->size() > kApplicationBytes) {
        return make_error("too_large", "the image is " + std::to_string(bytes->size()) + " bytes; the bootloader leaves " +
                                           std::to_string(kApplicationBytes) + " for the program");
    }
    if (!vectors_are_jumps(*bytes)) {
        return make_error("wrong_mcu", "the image does not start with the ATmega328P's 26 interrupt vectors "
                                       "(a JMP each): it was built for another MCU, or is not a program");
    }
    FirmwareImage image;
    image.version = banner_version(*bytes);
    image.bytes = std::move(bytes).value();
    return image;
}

Result<FirmwareImage> read_firmware_image(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return make_error("no_image", path.string() + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    auto image = parse_firmware_image(text.str());
    if (!image) return make_error(image.error().code, path.string() + ": " + image.error().message);
    return image;
}

}  // namespace armd::flash
