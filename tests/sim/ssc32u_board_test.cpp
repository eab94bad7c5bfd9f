// The simulated SSC-32U as a client sees it, line by line (the Lynxmotion SSC-32U user guide's
// command set), and once through a real Simulator's pty at the board's baud and at another.
#include "sim/ssc32u_board.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <functional>
#include <termios.h>
#include <unistd.h>

#include "sim/simulator.hpp"
#include "sim_fixture.hpp"

namespace armd::sim {
namespace {

std::string bytes(std::initializer_list<int> values) {
    std::string out;
    for (const int value : values) out.push_back(static_cast<char>(value));
    return out;
}

struct Rig {
    Ssc32uBoard board;
    std::string out;

    explicit Rig(Ssc32uSettings settings = {}) : board(settings) {
        board.set_output([this](std::string_view b) { out += b; });
    }
    void send(std::string_view line, std::uint32_t at_ms) { board.receive(line, at_ms); }
    // What the board answers to `line` within 5 ms (the guide's longest delay); leaves the board
    // 5 ms later.
    std::string ask(std::string_view line, std::uint32_t at_ms) {
        out.clear();
        board.receive(line, at_ms);
        board.advance_to(at_ms + 5);
        return std::exchange(out, {});
    }
    double pulse(int channel, std::uint32_t at_ms) {
        board.advance_to(at_ms);
        return board.pulses_us()[static_cast<std::size_t>(channel)];
    }
};

TEST(Ssc32uBoard, AMoveWithoutSOrTIsImmediateAndUnanswered) {
    Rig rig;
    rig.send("#0P1500#1P1000\r", 0);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 0), 1500);
    EXPECT_DOUBLE_EQ(rig.pulse(1, 0), 1000);
    rig.send("#5P2000\r", 10);
    EXPECT_DOUBLE_EQ(rig.pulse(5, 10), 2000);
    rig.send("#0P1800\r", 20);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 20), 1800) << "a channel with a pulse does not glide either";
    rig.board.advance_to(100);
    EXPECT_EQ(rig.out, "");
}

TEST(Ssc32uBoard, AGroupWithTStartsAndEndsTogether) {
    Rig rig;
    rig.send("#0P1000#1P2000\r", 0);
    rig.send("#0P2000#1P1500T1000\r", 100);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 600), 1500);
    EXPECT_DOUBLE_EQ(rig.pulse(1, 600), 1750);
    EXPECT_LT(rig.pulse(0, 1099), 2000);
    EXPECT_GT(rig.pulse(1, 1099), 1500);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 1100), 2000);
    EXPECT_DOUBLE_EQ(rig.pulse(1, 1100), 1500);
}

// 1000 µs at 1000 µs/s takes a second; the channel at 2000 µs/s waits for it, and so does a
// shorter T.
TEST(Ssc32uBoard, AGroupWithSLastsAsLongAsItsSlowestChannel) {
    Rig rig;
    rig.send("#0P1000#1P1000\r", 0);
    rig.send("#0P2000S1000#1P1500S2000T200\r", 0);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 500), 1500);
    EXPECT_DOUBLE_EQ(rig.pulse(1, 500), 1250);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 1000), 2000);
    EXPECT_DOUBLE_EQ(rig.pulse(1, 1000), 1500);
    // A T longer than any S needs sets the time.
    rig.send("#0P1000S10000T2000\r", 1000);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 2000), 1500);
}

TEST(Ssc32uBoard, AChannelWithoutAPulseJumpsWhileTheRestOfItsGroupGlides) {
    Rig rig;
    rig.send("#1P1000\r", 0);
    rig.send("#0P1500#1P2000T1000\r", 0);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 1), 1500);
    EXPECT_DOUBLE_EQ(rig.pulse(1, 500), 1500);
}

TEST(Ssc32uBoard, ANewGroupTakesOverAChannelFromWhereItIs) {
    Rig rig;
    rig.send("#0P1000\r", 0);
    rig.send("#0P2000T1000\r", 0);
    rig.send("#0P1000T500\r", 500);  // from 1500, halfway
    EXPECT_DOUBLE_EQ(rig.pulse(0, 750), 1250);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 1000), 1000);
}

TEST(Ssc32uBoard, PulsesOutsideTheRangeAreClampedAndP0TurnsAChannelOff) {
    Rig rig;
    rig.send("#0P100#1P3000#2P1500\r", 0);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 0), 500);
    EXPECT_DOUBLE_EQ(rig.pulse(1, 0), 2500);
    rig.send("#2P0\r", 1);
    EXPECT_DOUBLE_EQ(rig.pulse(2, 1), 0);
    EXPECT_EQ(rig.ask("QP0QP1QP2\r", 2), bytes({50, 250, 0}));
}

TEST(Ssc32uBoard, APulseOffsetMovesTheOutputButNotTheReportedPulse) {
    Rig rig;
    rig.send("#0P1500#1P1500#2P1500\r", 0);
    rig.send("#0PO-50#1PO+30#2PO250\r", 0);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 0), 1450);
    EXPECT_DOUBLE_EQ(rig.pulse(1, 0), 1530);
    EXPECT_DOUBLE_EQ(rig.pulse(2, 0), 1600) << "clamped to +100";
    EXPECT_EQ(rig.ask("QP0QP1\r", 1), bytes({150, 150}));
    rig.send("#0PO10\r", 10);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 10), 1510) << "a new offset replaces the old";
    EXPECT_EQ(rig.out, "");
}

TEST(Ssc32uBoard, EscDiscardsTheLineSoFar) {
    Rig rig;
    rig.send("#0P1500\x1b\r", 0);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 1), 0);
    rig.send("#0P15\x1b#0P2000\r", 2);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 2), 2000);
}

TEST(Ssc32uBoard, MalformedAndUnknownLinesAreIgnoredSilently) {
    Rig rig;
    for (const char* line : {"#32P1500", "#0P", "#0", "#0P1500T70000", "#0P1500T100#1P1500", "#0P1500Q",
                             "#0P1500#1PO10", "#0PO", "P1500", "T100", "QP", "QP32", "QPA", "Q1", "VX", "V",
                             "VAVI", "VERS", "STOP", "STOP32", "ABG", "AL", "QP0Q", "HELLO", ""}) {
        rig.send(std::string(line) + "\r", 0);
    }
    rig.board.advance_to(100);
    EXPECT_EQ(rig.out, "");
    for (int ch = 0; ch < 6; ++ch) EXPECT_DOUBLE_EQ(rig.board.pulses_us()[static_cast<std::size_t>(ch)], 0) << ch;
    EXPECT_EQ(rig.ask("VA\r", 100), bytes({255})) << "VAVI switched nothing: this is A's first read";
    rig.send("#0P1500\r", 200);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 200), 1500) << "the board still takes lines";
}

TEST(Ssc32uBoard, CaseSpacesTabsAndLineFeedsDoNotMatter) {
    Rig rig;
    rig.send("\n# 0 p 1200\t#1p1300 t 100\r\n", 0);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 0), 1200);
    EXPECT_DOUBLE_EQ(rig.pulse(1, 0), 1300);
    EXPECT_EQ(rig.ask("qp0 qp1\r", 10), bytes({120, 130}));
}

// 36 moves of 7 bytes are 252 bytes and fit the 256-byte buffer; 37 (259) do not, and the whole
// line is dropped, not run cut short.
TEST(Ssc32uBoard, ALineLongerThanTheBufferIsDiscarded) {
    Rig rig;
    auto moves = [](int count, int pulse) {
        std::string line;
        for (int i = 0; i < count; ++i) line += "#0P" + std::to_string(pulse);
        return line + "\r";
    };
    rig.send(moves(37, 1100), 0);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 0), 0);
    rig.send(moves(36, 1200), 1);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 1), 1200);
}

TEST(Ssc32uBoard, QAnswersPlusDuringATimedMoveAndDotAfterIt) {
    Rig rig;
    EXPECT_EQ(rig.ask("Q\r", 0), ".");
    rig.send("#0P1000\r", 10);
    rig.send("#0P2000T1000\r", 10);
    EXPECT_EQ(rig.ask("Q\r", 20), "+");
    EXPECT_EQ(rig.ask("Q\r", 1000), "+");
    EXPECT_EQ(rig.ask("Q\r", 1010), ".");
}

TEST(Ssc32uBoard, QpAnswersOneByteAPulseForEveryChannelAsked) {
    Rig rig;
    rig.send("#0P1500#1P2000#2P555#31P2500\r", 0);
    EXPECT_EQ(rig.ask("QP0QP1QP2QP31QP3\r", 1), bytes({150, 200, 55, 250, 0}));
    // During a move it is the pulse being output now.
    rig.send("#0P1000T1000\r", 10);
    EXPECT_EQ(rig.ask("QP0\r", 510), bytes({125}));
}

TEST(Ssc32uBoard, OnlyChannelsZeroToFiveReachTheServos) {
    Rig rig;
    rig.send("#6P1500#5P1400\r", 0);
    EXPECT_DOUBLE_EQ(rig.pulse(5, 0), 1400);
    EXPECT_EQ(rig.board.pulses_us().size(), 6u);
    EXPECT_EQ(rig.ask("QP6\r", 1), bytes({150}));
}

TEST(Ssc32uBoard, TheFirstAnalogReadIsInvalidAndLaterOnesGiveTheVoltage) {
    Rig rig({9600, 'C'});
    rig.board.ir_sample(2.0, 409, 0);
    EXPECT_EQ(rig.ask("VC\r", 0), bytes({255}));
    EXPECT_EQ(rig.ask("VC\r", 10), bytes({102})) << "2 V × 256 / 5 = 102.4";
    rig.board.ir_sample(3.5, 716, 20);
    EXPECT_EQ(rig.ask("VC\r", 20), bytes({179})) << "3.5 V × 256 / 5 = 179.2";
    rig.board.ir_sample(5.2, 1023, 30);
    EXPECT_EQ(rig.ask("VC\r", 30), bytes({255}));
    // Another input: its own first read, then what a floating input reads.
    EXPECT_EQ(rig.ask("VAVCVA\r", 40), bytes({255, 255, 0}));
}

TEST(Ssc32uBoard, DigitalReadsAnswerAsciiLevels) {
    Rig rig({9600, 'B'});
    rig.board.ir_sample(1.0, 205, 0);
    EXPECT_EQ(rig.ask("ABCDEF\r", 0), "101111") << "pull-ups high, the sensor's 1 V low";
    rig.board.ir_sample(3.0, 614, 10);
    EXPECT_EQ(rig.ask("B\r", 10), "1");
    rig.ask("VA\r", 20);
    EXPECT_EQ(rig.ask("A\r", 30), "0") << "A switched to analog: its pull-up is off";
}

// STOP halts one channel where it is; the rest of the group goes on, and Q waits out the
// group's time even when every channel of it has been stopped.
TEST(Ssc32uBoard, StopHaltsOneChannelAndTheGroupTimeRunsOn) {
    Rig rig;
    rig.send("#0P1000#1P1000#2P1000\r", 0);
    rig.send("#0P2000#1P2000T1000\r", 0);
    EXPECT_EQ(rig.ask("STOP 0\r", 500), "");
    EXPECT_DOUBLE_EQ(rig.pulse(0, 800), 1500);
    EXPECT_DOUBLE_EQ(rig.pulse(1, 800), 1800);
    rig.send("STOP1\r", 800);
    EXPECT_EQ(rig.ask("Q\r", 900), "+");
    EXPECT_DOUBLE_EQ(rig.pulse(1, 1100), 1800);
    EXPECT_EQ(rig.ask("Q\r", 1100), ".");
    rig.send("STOP2\r", 1200);
    EXPECT_DOUBLE_EQ(rig.pulse(2, 1200), 1000) << "a channel at rest stays";
}

TEST(Ssc32uBoard, ResetTurnsEveryPulseOffAndForgetsOffsetsAndAnalogInputs) {
    Rig rig({38400, 'A'});
    rig.board.ir_sample(2.0, 409, 0);
    rig.send("#0P1500#1P1500\r", 0);
    rig.send("#0PO50\r", 0);
    rig.send("#1P2000T1000\r", 0);
    EXPECT_EQ(rig.ask("VA\r", 10), bytes({255}));
    EXPECT_EQ(rig.ask("VA\r", 20), bytes({102}));
    rig.send("Q\r", 30);  // its answer is still waiting when the power dips
    rig.board.reset(FW_RESET_EXTERNAL, 30);
    rig.board.advance_to(100);
    EXPECT_EQ(rig.out, "") << "a reset prints nothing and loses what was not yet sent";
    for (int ch = 0; ch < 6; ++ch) EXPECT_DOUBLE_EQ(rig.board.pulses_us()[static_cast<std::size_t>(ch)], 0) << ch;
    EXPECT_EQ(rig.ask("QP0QP1\r", 100), bytes({0, 0}));
    EXPECT_EQ(rig.ask("Q\r", 110), ".");
    EXPECT_EQ(rig.ask("VA\r", 120), bytes({255})) << "A is digital again: this read is invalid";
    rig.send("#0P1500\r", 130);
    EXPECT_DOUBLE_EQ(rig.pulse(0, 130), 1500) << "the offset is gone";
    EXPECT_EQ(rig.board.uart_baud(), 38400u);
}

// The guide: 50 µs to 5 ms after the CR. Here: never at once, always within 5 ms.
TEST(Ssc32uBoard, RepliesComeAfterALatencyOfAtMostFiveMilliseconds) {
    Rig rig;
    std::uint32_t at = 100;
    for (const char* line : {"Q\r", "QP0\r", "VA\r", "A\r", "VER\r"}) {
        rig.out.clear();
        rig.send(line, at);
        rig.board.advance_to(at);
        EXPECT_EQ(rig.out, "") << line;
        rig.board.advance_to(at + 5);
        EXPECT_FALSE(rig.out.empty()) << line;
        at += 10;
    }
}

TEST(Ssc32uBoard, VerAnswersAVersionLineEndingInCr) {
    Rig rig;
    EXPECT_EQ(rig.ask("VER\r", 0), "SSC32-V2.50USB\r");
}

TEST(Ssc32uBoard, SettingsTheBoardDoesNotHaveAreRefused) {
    EXPECT_EQ(Ssc32uBoard({115200, 'H'}).uart_baud(), 115200u);
    EXPECT_THROW(Ssc32uBoard({57600, 'A'}), std::invalid_argument);
    EXPECT_THROW(Ssc32uBoard({9600, 'I'}), std::invalid_argument);
    EXPECT_THROW(Ssc32uBoard({9600, 'a'}), std::invalid_argument);
}

TEST(Ssc32uBoard, ASimulatorRefusesAFirmwareImageForIt) {
    boost::asio::io_context io;
    SimOptions options;
    options.board = BoardKind::ssc32u;
    options.pty = false;
    options.firmware_elf = "armfw.elf";
    EXPECT_THROW(Simulator(io, testing::shipped_arm(), testing::shipped_sensor(), testing::scenario("empty-area"),
                           options),
                 std::runtime_error);
}

// Through a real Simulator and its pty: the client writes VER at `send_baud`, then (before the
// simulator runs, so before the board can answer) sets its end to `read_baud` and reads what
// comes back within 50 ms of board time.
class Ssc32uOverPty {
public:
    explicit Ssc32uOverPty(std::uint32_t board_baud)
        : sim_(io_, testing::shipped_arm(), testing::shipped_sensor(), testing::scenario("empty-area"),
               options(board_baud)) {}
    ~Ssc32uOverPty() {
        if (fd_ >= 0) ::close(fd_);
    }

    // Board time when the whole answer had arrived, at the board's own speed.
    std::uint32_t ver_answered_ms(speed_t baud) {
        const std::string answer = "SSC32-V2.50USB\r";
        return answer_to_ver(baud, baud, [&](const std::string& read) { return read == answer; });
    }

    std::string answer_to_ver(speed_t send_baud, speed_t read_baud) {
        std::string read;
        answer_to_ver(send_baud, read_baud, [&](const std::string& so_far) {
            read = so_far;
            return sim_.now_ms() >= 50;
        });
        return read;
    }

private:
    // Writes VER, then reads until `done` says what was read is enough; the board time then.
    std::uint32_t answer_to_ver(speed_t send_baud, speed_t read_baud, const std::function<bool(const std::string&)>& done) {
        fd_ = ::open(sim_.pty_path().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        EXPECT_GE(fd_, 0);
        set_speed(send_baud);
        EXPECT_EQ(::write(fd_, "VER\r", 4), 4);
        EXPECT_TRUE(run_until([&] { return sim_.line_counters().from_host == 4; }));
        set_speed(read_baud);
        sim_.start();
        std::string read;
        EXPECT_TRUE(run_until([&] {
            char buffer[64];
            for (ssize_t n; (n = ::read(fd_, buffer, sizeof buffer)) > 0;) {
                read.append(buffer, static_cast<std::size_t>(n));
            }
            return done(read);
        }));
        return sim_.now_ms();
    }

    static SimOptions options(std::uint32_t board_baud) {
        SimOptions options;
        options.board = BoardKind::ssc32u;
        options.ssc32u.baud = board_baud;
        return options;
    }
    void set_speed(speed_t speed) {
        termios tio{};
        ::tcgetattr(fd_, &tio);
        ::cfmakeraw(&tio);
        ::cfsetspeed(&tio, speed);
        ::tcsetattr(fd_, TCSANOW, &tio);
    }
    // The simulator's loop runs until `done`, at most 5 s of wall time.
    bool run_until(const std::function<bool()>& done) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (!done()) {
            if (std::chrono::steady_clock::now() > deadline) return false;
            io_.restart();
            io_.run_for(std::chrono::milliseconds(5));
        }
        return true;
    }

    boost::asio::io_context io_;
    Simulator sim_;
    int fd_ = -1;
};

TEST(Ssc32uBoard, ThroughThePtyVerIsAnsweredAtTheBoardsBaud) {
    EXPECT_EQ(Ssc32uOverPty(9600).answer_to_ver(B9600, B9600), "SSC32-V2.50USB\r");
    EXPECT_EQ(Ssc32uOverPty(115200).answer_to_ver(B115200, B115200), "SSC32-V2.50USB\r");
}

// VER's 4 bytes in and 15 back take 19.8 ms on the wire at 9600 baud, 1.7 ms at 115200, plus the
// board's reply delay and the simulator's 2 ms steps.
TEST(Ssc32uBoard, ThroughThePtyTheAnswerTakesItsTimeOnTheWire) {
    const auto at_9600 = Ssc32uOverPty(9600).ver_answered_ms(B9600);
    EXPECT_GE(at_9600, 19u);
    EXPECT_LE(at_9600, 19u + 5u + 4u);
    EXPECT_LE(Ssc32uOverPty(115200).ver_answered_ms(B115200), 2u + 5u + 4u);
}

TEST(Ssc32uBoard, ThroughThePtyAClientAtAnotherBaudReadsGarbage) {
    const std::string garbled = Ssc32uOverPty(9600).answer_to_ver(B9600, B115200);
    EXPECT_FALSE(garbled.empty());
    EXPECT_EQ(garbled.find("SSC32"), std::string::npos) << garbled;
    // Sent at the wrong speed, VER itself arrives as garbage and gets no answer.
    EXPECT_EQ(Ssc32uOverPty(9600).answer_to_ver(B38400, B38400).find("SSC32"), std::string::npos);
}

}  // namespace
}  // namespace armd::sim
