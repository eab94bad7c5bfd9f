#pragma once
// Debian's mosquitto as a child process on a free loopback port, with a password file and an
// ACL (docs/fleet.md "Broker ACLs"), persistence (a stopped broker comes back with its sessions
// and their queued messages), and the users the tests log in as:
//   cell     readwrite <prefix>/#                the armd cells
//   consumer read <prefix>/#, write requests     a plant's client
//   viewer   read <prefix>/#                     may watch, may not ask
// Anonymous clients are refused. Throws std::runtime_error when mosquitto cannot be started.
#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <string>

namespace armd::mqtt::test {

class Broker {
public:
    // With tls, the only listener speaks MQTT over TLS (mqtts://) with a certificate for
    // 127.0.0.1 signed by a CA made for this broker (ca_file()).
    explicit Broker(std::string prefix = "armd", bool tls = false);
    ~Broker();
    Broker(const Broker&) = delete;
    Broker& operator=(const Broker&) = delete;

    std::uint16_t port() const { return port_; }
    std::string url() const { return (tls_ ? "mqtts://127.0.0.1:" : "mqtt://127.0.0.1:") + std::to_string(port_); }
    std::filesystem::path ca_file() const { return dir_ / "ca.pem"; }
    const std::filesystem::path& dir() const { return dir_; }
    // A file holding `user`'s password, for armd's --mqtt-password-file.
    std::filesystem::path password_file(const std::string& user) const;
    static std::string password(const std::string& user) { return user + "-secret"; }

    // SIGTERM: the broker saves its sessions and queued messages, and closes every connection.
    void stop();
    // SIGKILL, no goodbye: what a crashed broker does. What it had acknowledged but not yet
    // saved or passed on is lost with it (docs/fleet.md "Limits").
    void kill();
    // Starts it again on the same port, with what it had persisted; waits until it listens.
    void start();

private:
    void end(int sig);

    std::filesystem::path dir_;
    std::uint16_t port_ = 0;
    bool tls_ = false;
    pid_t pid_ = -1;
};

}  // namespace armd::mqtt::test
