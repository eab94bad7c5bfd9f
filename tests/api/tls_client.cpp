#include "tls_client.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/asio/use_future.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>
#include <openssl/pem.h>
#include <openssl/x509v3.h>

#include <cstdio>
#include <functional>
#include <memory>
#include <stdexcept>

#include "reply_from_beast.hpp"

namespace armd::api::test {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
namespace ssl = net::ssl;
namespace websocket = beast::websocket;
using TlsStream = beast::ssl_stream<beast::tcp_stream>;

template <class T, void (*Free)(T*)>
using Owned = std::unique_ptr<T, decltype([](T* p) { Free(p); })>;
void close_file(FILE* file) { std::fclose(file); }

void check(bool ok, const char* what) {
    if (!ok) throw std::runtime_error(std::string("test certificate: ") + what);
}

void write_pem(const std::filesystem::path& path, const std::function<int(FILE*)>& write) {
    Owned<FILE, close_file> file(std::fopen(path.c_str(), "w"));
    check(file != nullptr, "cannot create a file");
    check(write(file.get()) == 1, "cannot write PEM");
}

// Verifies the server as a browser would: the chain up to `trusted`, and 127.0.0.1 in its names.
ssl::context client_context(const std::filesystem::path& trusted) {
    ssl::context context(ssl::context::tls_client);
    context.load_verify_file(trusted.string());
    context.set_verify_mode(ssl::verify_peer);
    return context;
}

net::awaitable<void> open_tls(TlsStream& stream, std::uint16_t port) {
    auto& tcp = beast::get_lowest_layer(stream);
    tcp.expires_after(std::chrono::seconds(10));
    co_await tcp.async_connect(net::ip::tcp::endpoint(net::ip::make_address("127.0.0.1"), port),
                               net::use_awaitable);
    stream.set_verify_callback(ssl::host_name_verification("127.0.0.1"));
    co_await stream.async_handshake(ssl::stream_base::client, net::use_awaitable);
}

// Runs one coroutine to its end on `io`; its exception (a failed step) comes out as a message.
std::optional<std::string> run(net::io_context& io, net::awaitable<void> task) {
    auto done = net::co_spawn(io, std::move(task), net::use_future);
    io.restart();
    io.run();
    try {
        done.get();
        return std::nullopt;
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
}

}  // namespace

TestCertificate make_test_certificate(const std::filesystem::path& dir, const std::string& stem) {
    Owned<EVP_PKEY, EVP_PKEY_free> key(EVP_EC_gen("P-256"));
    check(key != nullptr, "cannot make a key");
    Owned<X509, X509_free> cert(X509_new());
    X509_set_version(cert.get(), 2);
    ASN1_INTEGER_set(X509_get_serialNumber(cert.get()), 1);
    X509_gmtime_adj(X509_getm_notBefore(cert.get()), -60);
    X509_gmtime_adj(X509_getm_notAfter(cert.get()), 24 * 3600);
    X509_set_pubkey(cert.get(), key.get());
    X509_NAME* name = X509_get_subject_name(cert.get());
    X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC,
                               reinterpret_cast<const unsigned char*>("armd test"), -1, -1, 0);
    X509_set_issuer_name(cert.get(), name);
    X509V3_CTX v3;
    X509V3_set_ctx_nodb(&v3);
    X509V3_set_ctx(&v3, cert.get(), cert.get(), nullptr, nullptr, 0);
    Owned<X509_EXTENSION, X509_EXTENSION_free> names(
        X509V3_EXT_conf_nid(nullptr, &v3, NID_subject_alt_name, "IP:127.0.0.1,DNS:localhost"));
    check(names && X509_add_ext(cert.get(), names.get(), -1) == 1, "cannot add the names");
    check(X509_sign(cert.get(), key.get(), EVP_sha256()) > 0, "cannot sign");
    TestCertificate out{dir / (stem + ".crt"), dir / (stem + ".key")};
    write_pem(out.certificate, [&](FILE* f) { return PEM_write_X509(f, cert.get()); });
    write_pem(out.key, [&](FILE* f) {
        return PEM_write_PrivateKey(f, key.get(), nullptr, nullptr, 0, nullptr, nullptr);
    });
    return out;
}

HttpReply https_request(std::uint16_t port, const std::filesystem::path& trusted,
                        const std::string& method, const std::string& target,
                        const Headers& headers, std::string* failure) {
    net::io_context io;
    ssl::context context = client_context(trusted);
    TlsStream stream(io, context);
    http::response<http::string_body> res;
    auto exchange = [&]() -> net::awaitable<void> {
        co_await open_tls(stream, port);
        http::request<http::string_body> req{http::string_to_verb(method), target, 11};
        req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
        req.set(http::field::connection, "close");
        for (const auto& [name, value] : headers) req.set(name, value);
        req.prepare_payload();
        co_await http::async_write(stream, req, net::use_awaitable);
        beast::flat_buffer buffer;
        co_await http::async_read(stream, buffer, res, net::use_awaitable);
    };
    if (auto failed = run(io, exchange())) {
        if (failure) *failure = *failed;
        return {};
    }
    return from_beast(res);
}

struct WssClient::Impl {
    net::io_context io;
    ssl::context context{ssl::context::tls_client};
    std::unique_ptr<websocket::stream<TlsStream>> ws;
    beast::flat_buffer buffer;
};

WssClient::WssClient() : impl_(std::make_unique<Impl>()) {}
WssClient::~WssClient() = default;

int WssClient::connect(std::uint16_t port, const std::filesystem::path& trusted,
                       const std::optional<std::string>& origin) {
    impl_->context = client_context(trusted);
    impl_->ws = std::make_unique<websocket::stream<TlsStream>>(impl_->io, impl_->context);
    auto& ws = *impl_->ws;
    ws.set_option(websocket::stream_base::decorator([origin](websocket::request_type& req) {
        if (origin) req.set(http::field::origin, *origin);
    }));
    websocket::response_type response;
    bool tls_up = false;
    auto handshake = [&]() -> net::awaitable<void> {
        co_await open_tls(ws.next_layer(), port);
        tls_up = true;
        co_await ws.async_handshake(response, "127.0.0.1:" + std::to_string(port), "/ws",
                                    net::use_awaitable);
    };
    (void)run(impl_->io, handshake());
    return tls_up ? static_cast<int>(response.result_int()) : 0;
}

void WssClient::send(const nlohmann::json& message) {
    auto& ws = *impl_->ws;
    auto write = [&]() -> net::awaitable<void> {
        beast::get_lowest_layer(ws).expires_after(std::chrono::seconds(5));
        ws.text(true);
        co_await ws.async_write(net::buffer(message.dump()), net::use_awaitable);
    };
    if (auto failed = run(impl_->io, write())) throw std::runtime_error("wss send: " + *failed);
}

std::optional<nlohmann::json> WssClient::read_type(const std::string& type,
                                                   std::chrono::milliseconds timeout) {
    auto& ws = *impl_->ws;
    std::optional<nlohmann::json> found;
    auto read = [&]() -> net::awaitable<void> {
        beast::get_lowest_layer(ws).expires_after(timeout);
        while (!found) {
            impl_->buffer.clear();
            co_await ws.async_read(impl_->buffer, net::use_awaitable);
            auto message = nlohmann::json::parse(beast::buffers_to_string(impl_->buffer.data()),
                                                 nullptr, false);
            if (message.value("type", "") == type || message.value("topic", "") == type) {
                found = std::move(message);
            }
        }
    };
    (void)run(impl_->io, read());
    return found;
}

}  // namespace armd::api::test
