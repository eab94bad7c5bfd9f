#pragma once
// Internal: the server's TLS settings, made once at start from the certificate and key files.
#include <boost/asio/ssl/context.hpp>

#include "api/config.hpp"
#include "common/result.hpp"

namespace armd::api {

// TLS 1.2 and 1.3 only, with OpenSSL's default ciphers for them. Error tls_failed naming the file
// and OpenSSL's reason (missing, not PEM, a key that is not the certificate's).
Result<boost::asio::ssl::context> tls_context(const TlsFiles& files);

}  // namespace armd::api
