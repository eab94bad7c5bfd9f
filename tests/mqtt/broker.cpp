#include "broker.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <stdexcept>
#include <thread>

namespace armd::mqtt::test {

namespace {

namespace fs = std::filesystem;

// A loopback port nobody holds now: the kernel's pick for a socket bound to port 0.
std::uint16_t free_port() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t size = sizeof address;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) != 0) {
        ::close(fd);
        throw std::runtime_error("no free loopback port");
    }
    ::close(fd);
    return ntohs(address.sin_port);
}

bool listening(std::uint16_t port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool up = ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
    ::close(fd);
    return up;
}

void write_file(const fs::path& file, const std::string& text) {
    std::ofstream out(file);
    out << text;
}

// mosquitto_passwd hashes the passwords into the file the broker reads.
void add_user(const fs::path& passwd, const std::string& user) {
    const std::string command = "mosquitto_passwd -b " + passwd.string() + " " + user + " " + Broker::password(user) + " 2>&1";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
}

void run(const std::string& command) {
    if (std::system((command + " >/dev/null 2>&1").c_str()) != 0) throw std::runtime_error("failed: " + command);
}

// A CA and a server certificate for 127.0.0.1 (as an IP subject alternative name, which the
// client checks), with openssl; returns the listener's TLS lines.
std::string make_certificates(const fs::path& dir) {
    const std::string d = dir.string();
    run("openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj '/CN=armd test CA' -keyout " + d + "/ca.key -out " + d + "/ca.pem");
    run("openssl req -newkey rsa:2048 -nodes -subj '/CN=127.0.0.1' -keyout " + d + "/server.key -out " + d + "/server.csr");
    write_file(dir / "san.ext", "subjectAltName=IP:127.0.0.1\n");
    run("openssl x509 -req -days 2 -in " + d + "/server.csr -CA " + d + "/ca.pem -CAkey " + d + "/ca.key -CAcreateserial -extfile " +
        d + "/san.ext -out " + d + "/server.pem");
    return "cafile " + d + "/ca.pem\ncertfile " + d + "/server.pem\nkeyfile " + d + "/server.key\n";
}

}  // namespace

Broker::Broker(std::string prefix, bool tls) : port_(free_port()), tls_(tls) {
    std::random_device seed;
    dir_ = fs::temp_directory_path() / ("armd-broker-" + std::to_string(seed()));
    fs::create_directories(dir_);
    write_file(dir_ / "passwd", "");
    for (const char* user : {"cell", "consumer", "viewer"}) add_user(dir_ / "passwd", user);
    write_file(dir_ / "acl", "user cell\ntopic readwrite " + prefix + "/#\ntopic readwrite homeassistant/#\n\n"
                             "user consumer\ntopic read " + prefix + "/#\ntopic read homeassistant/#\n"
                             "topic write " + prefix + "/+/api/request\n\n"
                             "user viewer\ntopic read " + prefix + "/#\n");
    // Started as root, mosquitto would switch to its own user, which cannot write its log and
    // persistence here: it stays whoever runs the tests.
    const passwd* me = ::getpwuid(::geteuid());
    write_file(dir_ / "mosquitto.conf",
               "user " + std::string(me ? me->pw_name : "root") + "\n"
               "listener " + std::to_string(port_) + " 127.0.0.1\n" + (tls ? make_certificates(dir_) : std::string()) +
               "allow_anonymous false\n"
               "password_file " + (dir_ / "passwd").string() + "\n"
               "acl_file " + (dir_ / "acl").string() + "\n"
               "persistence true\n"
               "persistence_location " + dir_.string() + "/\n"
               "log_dest file " + (dir_ / "mosquitto.log").string() + "\n"
               "log_type all\n");
    for (const char* user : {"cell", "consumer", "viewer"}) write_file(password_file(user), password(user) + "\n");
    start();
}

Broker::~Broker() {
    end(SIGKILL);
    std::error_code ec;
    fs::remove_all(dir_, ec);
}

fs::path Broker::password_file(const std::string& user) const { return dir_ / (user + ".password"); }

void Broker::start() {
    if (pid_ > 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, STDOUT_FILENO);
        ::dup2(null, STDERR_FILENO);
        const std::string conf = (dir_ / "mosquitto.conf").string();
        ::execlp("mosquitto", "mosquitto", "-c", conf.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    // Polled: a child's listen() sends no event this process could wait on.
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!listening(port_)) {
        if (std::chrono::steady_clock::now() > end)
            throw std::runtime_error("mosquitto did not listen on " + std::to_string(port_) + "; see " + (dir_ / "mosquitto.log").string());
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

void Broker::stop() { end(SIGTERM); }
void Broker::kill() { end(SIGKILL); }

void Broker::end(int sig) {
    if (pid_ <= 0) return;
    ::kill(pid_, sig);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
}

}  // namespace armd::mqtt::test
