#pragma once
// What a handler returns: status, content type, body and extra headers. Kept free of Beast so
// route code compiles fast; the session converts it.
#include <boost/asio/awaitable.hpp>
#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/result.hpp"

namespace armd::api {

// The next piece of a streamed body; "" ends it. An error cuts the answer short: the session
// closes the connection without the last chunk, so the client sees the body incomplete. A
// coroutine on the session's executor, so a piece made on another thread (the history's
// workers) is awaited rather than waited for.
using BodyChunks = std::function<boost::asio::awaitable<Result<std::string>>()>;

struct Response {
    unsigned status = 200;
    std::string content_type = "application/json";
    std::string body;
    std::vector<std::pair<std::string, std::string>> headers;
    // Set: the body is this instead of `body`, sent chunked (Transfer-Encoding: chunked) one
    // piece at a time, each written before the next is asked for, so the body is never held
    // whole and other sessions are served between the pieces.
    BodyChunks chunks;

    void set_header(std::string name, std::string value) {
        headers.emplace_back(std::move(name), std::move(value));
    }
};

Response json_response(const nlohmann::json& body, unsigned status = 200);
Response no_content();

// `{"error": {"code", "message", ...details}}`; details (an object) adds fields such as who holds
// the lease.
Response error_response(unsigned status, std::string_view code, std::string_view message);
Response error_response(unsigned status, std::string_view code, std::string_view message,
                        const nlohmann::json& details);
// A domain error with the status its route chooses (e.g. 422 for an unreachable pose); its
// field, when set, goes out as error.field.
Response error_response(unsigned status, const Error& error);
// An infrastructure error whose code fixes the status (see status_for_code).
Response error_response(const Error& error);

// The status of the codes this layer itself produces; unknown codes are 500.
unsigned status_for_code(std::string_view code);

}  // namespace armd::api
