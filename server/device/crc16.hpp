#pragma once
// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final XOR): the checksum of
// every line on the wire, both ways (docs/protocol.md).
#include <cstdint>
#include <string_view>

namespace armd::device {

std::uint16_t crc16_ccitt_false(std::string_view bytes);

}  // namespace armd::device
