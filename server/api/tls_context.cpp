#include "api/tls_context.hpp"

#include <openssl/ssl.h>
#include <openssl/x509.h>

#include <system_error>

#include "common/log.hpp"

namespace armd::api {
namespace {

namespace ssl = boost::asio::ssl;

Error tls_error(const std::filesystem::path& file, std::string_view what, std::string_view why) {
    return make_error("tls_failed", "TLS " + std::string(what) + " " + file.string() + ": " + std::string(why));
}

// A file armd cannot read is named as such: OpenSSL's own words for it ("system lib") say less.
Status readable(const std::filesystem::path& file, std::string_view what) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
        return tls_error(file, what, ec ? ec.message() : "not a file that can be read");
    }
    return Ok{};
}

// An expired certificate still serves, so the operator can reach the appliance to replace it,
// but browsers will warn about it: the log says so at start.
void warn_if_out_of_date(ssl::context& context, const std::filesystem::path& file) {
    const X509* certificate = SSL_CTX_get0_certificate(context.native_handle());
    if (!certificate) return;
    if (X509_cmp_current_time(X509_get0_notAfter(certificate)) < 0) {
        log::warn("tls.certificate_expired", {{"file", file.string()}});
    } else if (X509_cmp_current_time(X509_get0_notBefore(certificate)) > 0) {
        log::warn("tls.certificate_not_yet_valid", {{"file", file.string()}});
    }
}

}  // namespace

Result<ssl::context> tls_context(const TlsFiles& files) {
    if (auto ok = readable(files.certificate, "certificate"); !ok) return ok.error();
    if (auto ok = readable(files.key, "key"); !ok) return ok.error();
    ssl::context context(ssl::context::tls_server);
    context.set_options(ssl::context::default_workarounds | ssl::context::no_sslv2 |
                        ssl::context::no_sslv3 | ssl::context::no_tlsv1 |
                        ssl::context::no_tlsv1_1 | ssl::context::single_dh_use);
    boost::system::error_code ec;
    if (context.use_certificate_chain_file(files.certificate.string(), ec); ec) {
        return tls_error(files.certificate, "certificate", ec.message());
    }
    // OpenSSL checks the key against the certificate loaded before it.
    if (context.use_private_key_file(files.key.string(), ssl::context::pem, ec); ec) {
        return tls_error(files.key, "key", ec.message());
    }
    warn_if_out_of_date(context, files.certificate);
    return context;
}

}  // namespace armd::api
