#pragma once
// Internal to the test clients (test_client.cpp, tls_client.cpp): a Beast response as the
// Beast-free HttpReply the tests read.
#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>

#include <cctype>

#include "test_client.hpp"

namespace armd::api::test {

inline HttpReply from_beast(const boost::beast::http::response<boost::beast::http::string_body>& res) {
    HttpReply reply;
    reply.status = static_cast<int>(res.result_int());
    for (const auto& field : res) {
        std::string name(field.name_string());
        for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        reply.headers.emplace(std::move(name), std::string(field.value()));
    }
    reply.body = res.body();
    return reply;
}

}  // namespace armd::api::test
