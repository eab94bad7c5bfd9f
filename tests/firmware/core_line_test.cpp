// Framing: CRC, sequence numbers, line length, garbage, real-time bytes, banner.
#include "core_fixture.hpp"

TEST(Crc16, CheckValue)
{
    const char *check = "123456789";
    EXPECT_EQ(crc16(reinterpret_cast<const uint8_t *>(check), 9), 0x29B1);
}

TEST(Banner, NamesEveryResetCause)
{
    const char *names[] = {"power", "external", "brownout", "watchdog", "unknown"};
    for (int cause = FW_RESET_POWER; cause <= FW_RESET_UNKNOWN; cause++) {
        FakeBoard b;
        b.init(static_cast<fw_reset_cause>(cause));
        auto out = b.take();
        ASSERT_EQ(out.size(), 1u);
        EXPECT_EQ(out[0], std::string("ARMFW 1.0.0 proto 1 ch 6 caps crc,seq,ir,wdt,eeprom reset ") +
                              names[cause]);
    }
}

TEST_F(Core, BannerAgainOnRequest)
{
    auto out = b.send("$I");
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].rfind("ARMFW 1.0.0 proto 1", 0), 0u);
    EXPECT_EQ(out[1], "ok");
}

TEST_F(Core, SequenceNumberEchoed)
{
    EXPECT_EQ(b.reply("N12 H"), "ok N12");
    EXPECT_EQ(b.reply("N65535 H"), "ok N65535");
    EXPECT_EQ(b.reply("N7 BOGUS"), "error:3 N7 unknown command");
}

TEST_F(Core, MalformedSequenceNumber)
{
    EXPECT_EQ(b.reply("N65536 H"), "error:4 bad number");
    EXPECT_EQ(b.reply("N000001 H"), "error:4 bad number");
    EXPECT_EQ(b.reply("NX H"), "error:4 bad number");
    EXPECT_EQ(b.reply("N5H"), "error:4 bad number");
}

TEST_F(Core, ChecksumVerified)
{
    EXPECT_EQ(b.reply(FakeBoard::with_crc("N3 H")), "ok N3");
    std::string good = FakeBoard::with_crc("H");
    std::string lower = good;
    for (auto &ch : lower)
        ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    EXPECT_EQ(b.reply("H" + lower.substr(1)), "ok");
    std::string bad = good;
    bad.back() = bad.back() == '0' ? '1' : '0';
    EXPECT_EQ(b.reply(bad), "error:1 bad checksum");
    EXPECT_EQ(b.reply("H*12"), "error:1 bad checksum");
    EXPECT_EQ(b.reply("H*12345"), "error:1 bad checksum");
    EXPECT_EQ(b.reply("H*12G4"), "error:1 bad checksum");
}

TEST_F(Core, ChecksumMandatoryWithK)
{
    EXPECT_EQ(b.reply("$K=1"), "ok");
    EXPECT_EQ(b.reply("#0P1500"), "error:1 bad checksum");
    EXPECT_EQ(b.pulse[0], 0);
    EXPECT_EQ(b.reply(FakeBoard::with_crc("N4 #0P1500")), "ok N4");
    EXPECT_EQ(b.pulse[0], 3000);
    EXPECT_EQ(b.reply(FakeBoard::with_crc("$K=0")), "ok");
    EXPECT_EQ(b.reply("H"), "ok");
}

TEST_F(Core, LineOfEightyBytesAccepted)
{
    std::string line = "#0P1500" + std::string(80 - 7, ' ');
    EXPECT_EQ(b.reply(line), "ok");
    EXPECT_EQ(b.pulse[0], 3000);
}

TEST_F(Core, OverlongLineDiscardedWhole)
{
    std::string line = "#0P1500" + std::string(80 - 7, ' ') + "#1P1500";
    EXPECT_EQ(b.reply(line), "error:2 line too long");
    EXPECT_EQ(b.set_pulse_calls, 0);
    EXPECT_EQ(b.reply(std::string(1000, 'A')), "error:2 line too long");
    EXPECT_EQ(b.reply("H"), "ok");
}

TEST_F(Core, EmptyLinesIgnoredAndCrLfCountsOnce)
{
    EXPECT_TRUE(b.bytes("\r\n\n\r").empty());
    auto out = b.bytes("H\r\n");
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], "ok");
}

TEST_F(Core, ControlBytesInvalidateTheLine)
{
    EXPECT_EQ(b.reply(std::string("#0P15\x01") + "00"), "error:4 bad number");
    EXPECT_EQ(b.reply("\x7F"), "error:4 bad number");
    EXPECT_EQ(b.reply("\xC3\xA9"), "error:4 bad number");
    EXPECT_EQ(b.set_pulse_calls, 0);
}

TEST_F(Core, UnknownCommands)
{
    for (const char *line : {"X", "HH", "VERSION", "q", "$", "$Z=1", "$RS"})
        EXPECT_EQ(b.reply(line), "error:3 unknown command") << line;
}

TEST_F(Core, StatusMidLineDoesNotDisturbTheLine)
{
    auto out = b.bytes("#0P1?500\r");
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].rfind("<Idle|", 0), 0u);
    EXPECT_EQ(out[1], "ok");
    EXPECT_EQ(b.pulse[0], 3000);
}

TEST_F(Core, CancelDropsThePartialLine)
{
    EXPECT_TRUE(b.bytes("#0P1500\x18").empty());
    EXPECT_EQ(b.reply("H"), "ok");
    EXPECT_EQ(b.set_pulse_calls, 0);
}

// The stop acts at once; the line it landed in is refused (its first '!' spoiled it).
TEST_F(Core, EstopMidLineStopsAndRefusesThatLine)
{
    auto out = b.bytes("#0P1!!500\r");
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0], "ALARM:1 emergency stop");
    EXPECT_EQ(out[1].rfind("error:4", 0), 0u);
    EXPECT_EQ(b.reply("#0P1500"), "error:8 locked");
}

TEST_F(Core, StatusFormat)
{
    fw_ir_sample(b.core(), 311, 42);
    b.now = 1234;
    auto out = b.bytes("?");
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], "<Idle|P:0,0,0,0,0,0|M:000000|IR:311,42|T:1234>");
}

TEST_F(Core, QueryAndVersion)
{
    auto out = b.send("Q");
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0], ".");
    b.reply("#0P1500");
    b.reply("#0P1600T1000");
    out = b.send("Q");
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0], "+");
    out = b.send("VER");
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0], "ARMFW 1.0.0");
    EXPECT_EQ(out[1], "ok");
}

TEST(Cores, SeveralRunIndependently)
{
    FakeBoard a, c;
    a.init();
    c.init();
    a.take();
    c.take();
    a.reply("#0P1000");
    c.reply("#0P2000");
    EXPECT_EQ(a.pulse[0], 2000);
    EXPECT_EQ(c.pulse[0], 4000);
}
