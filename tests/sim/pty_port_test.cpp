// The pty's DTR line as clients see it: an open raises it (the board resets if it was down),
// the last close drops it unless the client cleared HUPCL. What a client does while the
// simulator's loop is busy (here: not running at all) is seen afterwards, in order.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <functional>
#include <termios.h>
#include <unistd.h>

#include "sim/pty_port.hpp"

namespace armd::sim {
namespace {

struct PortRig {
    boost::asio::io_context io;
    PtyPort port{io, std::nullopt};
    int resets = 0;
    int closes = 0;
    std::string received;

    PortRig() {
        port.set_handlers({[this] { ++resets; }, [this](std::string_view bytes) { received += bytes; },
                           [this] { ++closes; }});
    }
    // Everything the port has to handle, handled: the loop runs until it has nothing ready.
    void settle() {
        io.restart();
        io.poll();
    }
    // The port's own checks of the line are timed: the loop runs until `done`, at most 5 s.
    bool run_until(const std::function<bool()>& done) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (!done()) {
            if (std::chrono::steady_clock::now() > deadline) return false;
            io.restart();
            io.run_for(std::chrono::milliseconds(5));
        }
        return true;
    }
};

int open_client(const PortRig& rig, bool hang_up_on_close) {
    const int fd = ::open(rig.port.slave_path().c_str(), O_RDWR | O_NOCTTY);
    EXPECT_GE(fd, 0);
    termios tio{};
    ::tcgetattr(fd, &tio);
    if (hang_up_on_close) tio.c_cflag |= HUPCL;
    else tio.c_cflag &= ~HUPCL;
    ::tcsetattr(fd, TCSANOW, &tio);
    return fd;
}

TEST(PtyPort, ACloseAndReopenWhileTheLoopIsBusyIsStillAResetAndTheNewClientIsHeard) {
    PortRig rig;
    ::close(open_client(rig, true));  // DTR up, then down
    const int fd = open_client(rig, true);
    ASSERT_EQ(::write(fd, "0 ", 2), 2);
    rig.settle();
    EXPECT_EQ(rig.resets, 2);
    EXPECT_EQ(rig.closes, 1);
    EXPECT_TRUE(rig.port.is_open());
    for (int tries = 0; tries < 100 && rig.received.size() < 2; ++tries) {
        ::usleep(1000);
        rig.settle();
    }
    EXPECT_EQ(rig.received, "0 ");
    ::close(fd);
}

TEST(PtyPort, AClientThatClearsHupclLeavesDtrUpAndTheNextFindsTheBoardRunning) {
    PortRig rig;
    ::close(open_client(rig, false));
    const int fd = open_client(rig, false);
    rig.settle();
    EXPECT_EQ(rig.resets, 1) << "only the first open, onto a line whose DTR was down";
    EXPECT_TRUE(rig.port.is_open());
    ::close(fd);
    rig.settle();
    EXPECT_FALSE(rig.port.is_open());
    EXPECT_EQ(rig.closes, 2);
}

// Two programs on one port, their opens in one stall (inotify merges the two identical events
// into one): the line stays up until the last of them closes, and the board resets once.
TEST(PtyPort, ThePortStaysOpenUntilItsLastClientCloses) {
    PortRig rig;
    const int first = open_client(rig, true);
    const int second = ::open(rig.port.slave_path().c_str(), O_RDWR | O_NOCTTY);
    ASSERT_GE(second, 0);
    ::close(first);
    ASSERT_EQ(::write(second, "?", 1), 1);
    EXPECT_TRUE(rig.run_until([&] { return rig.port.is_open() && rig.received == "?"; }));
    ::close(second);
    EXPECT_TRUE(rig.run_until([&] { return !rig.port.is_open(); }));
    EXPECT_EQ(rig.resets, 1);
}

}  // namespace
}  // namespace armd::sim
