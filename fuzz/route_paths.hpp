#pragma once
// Shared by the request-body fuzzers: a route pattern made into a path a request can carry.
#include <string>
#include <string_view>

namespace armd::fuzz {

// "/api/jobs/{id}/stop" -> "/api/jobs/1/stop": any value reaches the handler, which validates it.
inline std::string concrete_path(std::string_view pattern) {
    std::string path;
    bool in_param = false;
    for (const char c : pattern) {
        if (c == '{') in_param = true, path += '1';
        else if (c == '}') in_param = false;
        else if (!in_param) path += c;
    }
    return path;
}

}  // namespace armd::fuzz
