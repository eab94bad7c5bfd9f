#include "api/router.hpp"

#include <algorithm>
#include <stdexcept>

#include "api/path_resolver.hpp"

namespace armd::api {
namespace {

std::vector<std::string> split_path(std::string_view path) {
    std::vector<std::string> segments;
    if (path.starts_with('/')) path.remove_prefix(1);
    while (true) {
        const auto slash = path.find('/');
        segments.emplace_back(path.substr(0, slash));
        if (slash == std::string_view::npos) break;
        path.remove_prefix(slash + 1);
    }
    return segments;
}

bool is_param(std::string_view segment) {
    return segment.size() > 2 && segment.front() == '{' && segment.back() == '}';
}

void validate_pattern(const std::string& pattern, const std::vector<std::string>& segments) {
    if (!pattern.starts_with('/')) throw std::invalid_argument("route must start with '/': " + pattern);
    for (const auto& segment : segments) {
        const bool has_brace = segment.find_first_of("{}") != std::string::npos;
        if (has_brace && !is_param(segment)) {
            throw std::invalid_argument("a parameter must be a whole segment: " + pattern);
        }
    }
}

// Parameters are decoded; a segment that does not decode cannot name anything, so no match.
bool match_segments(const Route& route, const std::vector<std::string>& path,
                    std::map<std::string, std::string, std::less<>>& params) {
    if (route.segments.size() != path.size()) return false;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const std::string& expected = route.segments[i];
        if (!is_param(expected)) {
            if (expected != path[i]) return false;
            continue;
        }
        auto value = percent_decode(path[i]);
        if (path[i].empty() || !value) return false;
        params[expected.substr(1, expected.size() - 2)] = std::move(value).value();
    }
    return true;
}

}  // namespace

std::string_view access_name(Access access) {
    switch (access) {
        case Access::open: return "open";
        case Access::public_read: return "public_read";
        case Access::token: return "token";
        case Access::control: return "control";
        case Access::emergency: return "emergency";
    }
    return "token";
}

void Router::add(std::string method, std::string pattern, RouteMeta meta, Handler handler) {
    auto segments = split_path(pattern);
    validate_pattern(pattern, segments);
    const bool duplicate = std::ranges::any_of(routes_, [&](const Route& route) {
        return route.method == method && route.segments == segments;
    });
    if (duplicate) throw std::invalid_argument("duplicate route " + method + " " + pattern);
    routes_.push_back(Route{std::move(method), std::move(pattern), std::move(meta),
                            std::move(handler), std::move(segments)});
}

void Router::add(std::string method, std::string pattern, RouteMeta meta, SyncHandler handler) {
    add(std::move(method), std::move(pattern), std::move(meta),
        Handler([handler = std::move(handler)](RequestContext& ctx)
                    -> boost::asio::awaitable<Response> { co_return handler(ctx); }));
}

void Router::add_schema(const std::string& name, nlohmann::json schema) {
    const auto [it, inserted] = schemas_.try_emplace(name, schema);
    if (!inserted && it->second != schema) throw std::invalid_argument("schema " + name + " declared twice");
}

Router::Match Router::match(std::string_view method, std::string_view path) const {
    const std::string_view wanted = method == "HEAD" ? "GET" : method;
    const auto segments = split_path(path);
    Match result;
    std::vector<std::string> allowed;
    for (const Route& route : routes_) {
        std::map<std::string, std::string, std::less<>> params;
        if (!match_segments(route, segments, params)) continue;
        allowed.push_back(route.method);
        if (route.method == "GET") allowed.emplace_back("HEAD");
        // The most literal pattern wins: /api/jobs/stats before /api/jobs/{id}.
        const bool better = !result.route || params.size() < result.params.size();
        if (route.method == wanted && better) {
            result.route = &route;
            result.params = std::move(params);
        }
    }
    if (!result.route) result.allowed = std::move(allowed);
    return result;
}

}  // namespace armd::api
