// The image checks that run before avrdude does: the board is never touched for a bad file.
#include <gtest/gtest.h>

#include "flash/firmware_image.hpp"
#include "intel_hex_writer.hpp"

namespace armd::flash {
namespace {

using testing::avr_program;
using testing::hex_record;
using testing::intel_hex;

TEST(FirmwareImage, TheShippedImageIsAnAtmega328pProgramWithItsVersion) {
    const auto image = read_firmware_image(ARMFW_HEX);
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(image->version, std::optional<std::string>("1.0.0"));
    EXPECT_GT(image->bytes.size(), 4000u);
    EXPECT_LE(image->bytes.size(), kApplicationBytes);
}

TEST(FirmwareImage, AProgramOfAnotherFirmwareHasNoVersion) {
    const auto image = parse_firmware_image(intel_hex(avr_program(512)));
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_FALSE(image->version.has_value());
    EXPECT_EQ(image->bytes.size(), 512u);
}

TEST(FirmwareImage, TheVersionIsReadFromTheBannerString) {
    const auto image = parse_firmware_image(intel_hex(avr_program(512, "ARMFW 2.3.1 proto ")));
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(image->version, std::optional<std::string>("2.3.1"));
}

TEST(FirmwareImage, ABadChecksumNamesItsLine) {
    std::string text = intel_hex(avr_program(256));
    const auto second = text.find('\n') + 1;
    text[second + 9] = text[second + 9] == '0' ? '1' : '0';  // a data digit of line 2
    const auto image = parse_firmware_image(text);
    ASSERT_FALSE(image.ok());
    EXPECT_EQ(image.error().code, "bad_hex");
    EXPECT_NE(image.error().message.find("line 2: bad checksum"), std::string::npos) << image.error().message;
}

TEST(FirmwareImage, ATruncatedFileIsRefused) {
    std::string text = intel_hex(avr_program(256));
    text.resize(text.rfind(':'));  // without the end-of-file record
    const auto image = parse_firmware_image(text);
    ASSERT_FALSE(image.ok());
    EXPECT_EQ(image.error().code, "bad_hex");
    EXPECT_NE(image.error().message.find("no end-of-file record"), std::string::npos) << image.error().message;
}

TEST(FirmwareImage, TextThatIsNotIntelHexIsRefused) {
    for (const std::string text : {"hello\n", ":10000\n", ":0G0000000C94\n", "\x7f" "ELF\x02\x01"}) {
        const auto image = parse_firmware_image(text);
        ASSERT_FALSE(image.ok()) << text;
        EXPECT_EQ(image.error().code, "bad_hex") << text;
    }
}

TEST(FirmwareImage, AnImageIntoTheBootloadersRoomIsTooLarge) {
    const auto image = parse_firmware_image(intel_hex(avr_program(kApplicationBytes + 2)));
    ASSERT_FALSE(image.ok());
    EXPECT_EQ(image.error().code, "too_large");
    EXPECT_NE(image.error().message.find("30720"), std::string::npos) << image.error().message;
    EXPECT_TRUE(parse_firmware_image(intel_hex(avr_program(kApplicationBytes))).ok());
}

TEST(FirmwareImage, AnImageForABiggerMcuIsRefused) {
    // An ATmega2560 image reaches past 64 KB through an extended address record.
    const auto image = parse_firmware_image(intel_hex(avr_program(128), 0x1F000));
    ASSERT_FALSE(image.ok());
    EXPECT_EQ(image.error().code, "wrong_mcu");
}

TEST(FirmwareImage, AnImageWithoutTheVectorTableIsRefused) {
    // An ATtiny's vectors are single-word RJMPs; a data file has none at all.
    std::vector<std::uint8_t> attiny(512, 0x00);
    for (std::size_t v = 0; v < 26; ++v) attiny[v * 2 + 1] = 0xC0;
    for (const auto& bytes : {attiny, std::vector<std::uint8_t>(512, 0xFF)}) {
        const auto image = parse_firmware_image(intel_hex(bytes));
        ASSERT_FALSE(image.ok());
        EXPECT_EQ(image.error().code, "wrong_mcu");
    }
}

TEST(FirmwareImage, AnUnreadableFileSaysSo) {
    const auto image = read_firmware_image("/nonexistent/armfw.hex");
    ASSERT_FALSE(image.ok());
    EXPECT_EQ(image.error().code, "no_image");
    EXPECT_NE(image.error().message.find("/nonexistent/armfw.hex"), std::string::npos);
}

TEST(FirmwareImage, UnknownRecordTypesAreRefused) {
    const auto image = parse_firmware_image(hex_record(0x07, 0, {1}) + hex_record(0x01, 0, {}));
    ASSERT_FALSE(image.ok());
    EXPECT_EQ(image.error().code, "bad_hex");
}

}  // namespace
}  // namespace armd::flash
