#pragma once
// A client of a running armd's REST API for the subcommands that talk to one: JSON in and out,
// the token on every request, the control lease once taken. Plain HTTP; one connection per
// request, so a poll loop never meets a connection the server closed as idle.
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "common/result.hpp"

namespace armd::app {

class ApiClient {
public:
    // `url`: http://HOST[:PORT] (port 80 when none). Error code "usage" for anything else.
    static Result<ApiClient> open(std::string_view url, std::string token);

    // The answer's JSON (null for an empty body) on a 2xx status. Otherwise the server's error
    // object as an Error: its code and message, "field", and the rest ("step", "zone", "link",
    // ...) as context; code "unreachable" when armd did not answer.
    Result<nlohmann::json> request(std::string_view method, const std::string& target,
                                   const nlohmann::json& body = nullptr);

    // POST /api/lease; every later request carries X-Lease-Id (and so renews it).
    Status take_lease(std::string_view holder);
    Status release_lease();

private:
    ApiClient(std::string authority, std::string host, std::string port, std::string token);

    std::string authority_;  // the Host header: as the URL gave it
    std::string host_;
    std::string port_;
    std::string token_;
    std::string lease_id_;
    std::chrono::seconds timeout_{30};
};

// A URL path segment with everything but [A-Za-z0-9_.~-] percent-encoded.
std::string url_segment(std::string_view text);

// The error's message with its field and context appended, "… (step 3.2, zone shelf)", for people.
std::string describe(const Error& error);

}  // namespace armd::app
