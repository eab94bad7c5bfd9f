// $ settings: values, refusals, EEPROM persistence and corruption; reports and IR pushes.
#include "core_fixture.hpp"

namespace {

const std::vector<std::string> factory = {
    "$L0=500,2500", "$L1=500,2500", "$L2=500,2500", "$L3=500,2500", "$L4=500,2500",
    "$L5=500,2500", "$C0=180",      "$C1=830",      "$C2=285",      "$C3=450",
    "$C4=180",      "$C5=340",      "$B=2250",      "$W=1000",      "$R=0",
    "$P=0",         "$K=0",         "ok"};

}  // namespace

TEST_F(Core, FactorySettingsOnBlankEeprom)
{
    EXPECT_EQ(b.send("$$"), factory);
}

TEST_F(Core, SettingsAccepted)
{
    for (const char *line : {"$L0=600,2400", "$L5=500,2500", "$C1=0", "$C2=5000", "$B=0",
                             "$B=20000", "$W=0", "$W=100", "$W=60000", "$R=0", "$R=20",
                             "$R=60000", "$P=1", "$P=0", "$K=0"})
        EXPECT_EQ(b.reply(line), "ok") << line;
}

TEST_F(Core, SettingsRefused)
{
    for (const char *line : {"$L0=400,2500", "$L0=500,2600", "$L0=1500,1500", "$L0=2000,1000",
                             "$C0=5001", "$B=20001", "$W=99", "$W=60001", "$R=19", "$R=60001",
                             "$P=2", "$K=2"})
        EXPECT_EQ(b.reply(line), "error:9 bad setting") << line;
    for (const char *line : {"$L6=500,2500", "$C6=100", "$L255=500,2500"})
        EXPECT_EQ(b.reply(line), "error:5 bad channel") << line;
    for (const char *line : {"$L0=500", "$L0=,2500", "$L0=500,2500,", "$B=", "$B=x", "$B=1 ",
                             "$W=-1", "$C=100", "$L=500,2500", "$B=99999"})
        EXPECT_EQ(b.reply(line), "error:4 bad number") << line;
    for (const char *line : {"$B", "$L0", "$C0:5", "$Q=1"})
        EXPECT_EQ(b.reply(line), "error:3 unknown command") << line;
    EXPECT_EQ(b.send("$$"), factory);
}

TEST_F(Core, SavedSettingsSurviveAReset)
{
    b.reply("$L3=1000,2000");
    b.reply("$C3=123");
    b.reply("$B=1500");
    b.reply("$W=250");
    b.reply("$R=100");
    b.reply("$P=1");
    b.init();
    b.take();
    auto out = b.send("$$");
    ASSERT_EQ(out.size(), factory.size());
    EXPECT_EQ(out[3], "$L3=1000,2000");
    EXPECT_EQ(out[9], "$C3=123");
    EXPECT_EQ(out[12], "$B=1500");
    EXPECT_EQ(out[13], "$W=250");
    EXPECT_EQ(out[14], "$R=0");  // not saved
    EXPECT_EQ(out[15], "$P=0");  // not saved
    EXPECT_EQ(b.reply("#3P999"), "error:6 outside limits");
}

TEST_F(Core, CorruptEepromLoadsFactoryDefaults)
{
    b.reply("$B=1500");
    for (size_t i = 0; i < FW_EEPROM_BYTES; i++) {
        FakeBoard c;
        c.eeprom = b.eeprom;
        c.eeprom[i] ^= 0x01;
        c.init();
        c.take();
        auto out = c.send("$$");
        ASSERT_EQ(out.size(), factory.size());
        bool in_record = out[12] == "$B=2250";
        bool untouched = out[12] == "$B=1500";
        EXPECT_TRUE(in_record || untouched) << i;
        if (in_record) {
            EXPECT_EQ(out, factory) << i;
        }
    }
}

TEST_F(Core, ValidCrcButOutOfRangeValueLoadsDefaults)
{
    // A record from a buggy writer: min above max, correctly checksummed.
    b.reply("$L0=500,2500");
    auto rec = b.eeprom;
    rec[2] = 0xC4;  // min_us[0] = 2500 (0x09C4)
    rec[3] = 0x09;
    rec[14] = 0xF4;  // max_us[0] = 500 (0x01F4)
    rec[15] = 0x01;
    uint16_t crc = crc16(rec.data(), 40);
    rec[40] = static_cast<uint8_t>(crc);
    rec[41] = static_cast<uint8_t>(crc >> 8);
    FakeBoard c;
    c.eeprom = rec;
    c.init();
    c.take();
    EXPECT_EQ(c.send("$$"), factory);
}

TEST_F(Core, EepromWriteFailureReported)
{
    b.eeprom_broken = true;
    EXPECT_EQ(b.reply("$B=1000"), "error:10 eeprom failed");
    EXPECT_EQ(b.reply("$RST"), "error:10 eeprom failed");
}

TEST_F(Core, RestoreFactorySettings)
{
    b.reply("$L0=1000,2000");
    b.reply("$B=100");
    EXPECT_EQ(b.reply("$RST"), "ok");
    EXPECT_EQ(b.send("$$"), factory);
    b.init();
    b.take();
    EXPECT_EQ(b.send("$$"), factory);
}

TEST_F(Core, PeriodicStatusReports)
{
    b.reply("$R=100");
    EXPECT_TRUE(b.frames(4).empty());
    auto out = b.frames(1);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], "<Idle|P:0,0,0,0,0,0|M:000000|IR:0,0|T:100>");
    EXPECT_EQ(b.frames(50).size(), 10u);
    b.reply("$R=0");
    EXPECT_TRUE(b.frames(50).empty());
}

TEST_F(Core, IrSamplesPushedWithP)
{
    fw_ir_sample(b.core(), 100, 5);
    EXPECT_TRUE(b.take().empty());
    b.reply("$P=1");
    fw_ir_sample(b.core(), 1023, 43);
    auto out = b.take();
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], "IR:1023,43");
    EXPECT_EQ(status_field("IR"), "1023,43");
}
