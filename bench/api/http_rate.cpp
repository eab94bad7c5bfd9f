#include "http_rate.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
#include <thread>

#include "armd_process.hpp"

namespace bench {

namespace fs = std::filesystem;
namespace asio = boost::asio;
namespace http = boost::beast::http;

namespace {

std::string run_command(const std::string& command) {
    std::string out;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return out;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
    ::pclose(pipe);
    return out;
}

void write_nginx_conf(const fs::path& dir, std::uint16_t port) {
    std::ofstream conf(dir / "nginx.conf");
    conf << "worker_processes 1;\n"
            "pid " << (dir / "nginx.pid").string() << ";\n"
            "error_log " << (dir / "error.log").string() << ";\n"
            "events { worker_connections 256; }\n"
            "http {\n"
            "  access_log off;\n"
            "  client_body_temp_path " << dir.string() << ";\n"
            "  proxy_temp_path " << dir.string() << ";\n"
            "  fastcgi_temp_path " << dir.string() << ";\n"
            "  uwsgi_temp_path " << dir.string() << ";\n"
            "  scgi_temp_path " << dir.string() << ";\n"
            "  server {\n"
            "    listen 127.0.0.1:" << port << ";\n"
            "    root " << (dir / "www").string() << ";\n"
            "  }\n"
            "}\n";
}

bool wait_for_get(std::uint16_t port) {
    for (int i = 0; i < 50; ++i) {
        if (http_get_body(port, "/status.json", "")) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
}

}  // namespace

std::optional<double> wrk_rate(const std::string& url, const std::string& header, const WrkRun& run) {
    std::string command = "wrk -t" + std::to_string(run.threads) + " -c" + std::to_string(run.connections) +
                          " -d" + std::to_string(run.seconds) + "s";
    if (!header.empty()) command += " -H '" + header + "'";
    const std::string out = run_command(command + " " + url + " 2>&1");
    // A server that answers errors fast would look good: any such line voids the run.
    if (out.find("Non-2xx") != std::string::npos || out.find("Socket errors") != std::string::npos) return std::nullopt;
    std::smatch m;
    if (!std::regex_search(out, m, std::regex(R"(Requests/sec:\s+([0-9.]+))"))) return std::nullopt;
    return std::stod(m[1]);
}

std::optional<std::string> http_get_body(std::uint16_t port, const std::string& target, const std::string& token) {
    try {
        asio::io_context io;
        asio::ip::tcp::socket socket(io);
        socket.connect({asio::ip::make_address("127.0.0.1"), port});
        http::request<http::empty_body> req{http::verb::get, target, 11};
        req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
        if (!token.empty()) req.set("X-Api-Key", token);
        http::write(socket, req);
        boost::beast::flat_buffer buffer;
        http::response<http::string_body> res;
        http::read(socket, buffer, res);
        if (res.result() != http::status::ok) return std::nullopt;
        return res.body();
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

std::optional<double> nginx_rate(std::size_t bytes, const WrkRun& run) {
    std::string pattern = (fs::temp_directory_path() / "armd-bench-nginx-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) return std::nullopt;
    const fs::path dir = pattern;
    fs::create_directory(dir / "www");
    std::ofstream(dir / "www/status.json") << std::string(bytes, 'x');
    const std::uint16_t port = free_port();
    write_nginx_conf(dir, port);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::execlp("nginx", "nginx", "-e", (dir / "error.log").c_str(), "-c", (dir / "nginx.conf").c_str(), "-g",
                 "daemon off;", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    std::optional<double> rate;
    if (wait_for_get(port)) rate = wrk_rate("http://127.0.0.1:" + std::to_string(port) + "/status.json", "", run);
    // SIGQUIT: nginx's graceful stop, which also ends its worker.
    ::kill(pid, SIGQUIT);
    ::waitpid(pid, nullptr, 0);
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    return rate;
}

}  // namespace bench
