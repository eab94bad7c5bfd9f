// The port checks, made before the board is touched: what is missing, what is not a port, who
// holds it.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "flash/serial_port_access.hpp"

extern char** environ;

namespace armd::flash {
namespace {

TEST(SerialPortAccess, AMissingPortSaysSo) {
    const auto checked = check_port_access("/dev/ttyUSB-armd-none", ::getpid());
    ASSERT_FALSE(checked.ok());
    EXPECT_EQ(checked.error().code, "no_such_port");
    EXPECT_NE(checked.error().message.find("/dev/ttyUSB-armd-none"), std::string::npos);
}

TEST(SerialPortAccess, AFileIsNotAPort) {
    const auto checked = check_port_access("/etc/hostname", ::getpid());
    ASSERT_FALSE(checked.ok());
    EXPECT_EQ(checked.error().code, "no_such_port");
    EXPECT_NE(checked.error().message.find("not a serial port"), std::string::npos);
}

// Another program with the port open (here `sleep`, its stdin on the pty) is named with its pid;
// this process's own descriptors are not another program's.
TEST(SerialPortAccess, AnotherProgramHoldingThePortIsNamed) {
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    ASSERT_GE(master, 0);
    ASSERT_EQ(::grantpt(master), 0);
    ASSERT_EQ(::unlockpt(master), 0);
    const std::string slave = ::ptsname(master);
    const int own = ::open(slave.c_str(), O_RDWR | O_NOCTTY);
    ASSERT_GE(own, 0);
    EXPECT_TRUE(check_port_access(slave, ::getpid()).ok());

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, slave.c_str(), O_RDWR | O_NOCTTY, 0);
    const char* argv[] = {"sleep", "30", nullptr};
    pid_t pid = -1;
    ASSERT_EQ(::posix_spawnp(&pid, "sleep", &actions, nullptr, const_cast<char**>(argv), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    // Until the child has opened the pty, it is not holding it: wait for it to be seen.
    Status checked = Ok{};
    for (int i = 0; i < 200 && checked.ok(); ++i) {
        checked = check_port_access(slave, ::getpid());
        if (checked.ok()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(pid, SIGTERM);
    ::waitpid(pid, nullptr, 0);
    ::close(own);
    ::close(master);
    ASSERT_FALSE(checked.ok());
    EXPECT_EQ(checked.error().code, "port_busy");
    EXPECT_NE(checked.error().message.find("sleep (pid " + std::to_string(pid) + ")"), std::string::npos)
        << checked.error().message;
}

}  // namespace
}  // namespace armd::flash
