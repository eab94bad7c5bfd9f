#include "api/request_context.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "api/path_resolver.hpp"

namespace armd::api {
namespace {

bool iequals(std::string_view a, std::string_view b) {
    return std::ranges::equal(a, b, [](unsigned char x, unsigned char y) {
        return std::tolower(x) == std::tolower(y);
    });
}

// A query value that fails to decode is kept raw: a handler validating it then reports it,
// rather than the parameter silently vanishing.
std::string decode_query_part(std::string_view part) {
    std::string spaced(part);
    std::ranges::replace(spaced, '+', ' ');
    auto decoded = percent_decode(spaced);
    return decoded ? std::move(decoded).value() : spaced;
}

std::map<std::string, std::string, std::less<>> parse_query(std::string_view query) {
    std::map<std::string, std::string, std::less<>> out;
    while (!query.empty()) {
        const auto amp = query.find('&');
        const auto pair = query.substr(0, amp);
        query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
        if (pair.empty()) continue;
        const auto eq = pair.find('=');
        auto key = decode_query_part(pair.substr(0, eq));
        auto value = eq == std::string_view::npos ? std::string{} : decode_query_part(pair.substr(eq + 1));
        out.try_emplace(std::move(key), std::move(value));
    }
    return out;
}

}  // namespace

RequestContext::RequestContext(Request request) : request_(std::move(request)) {
    const std::string_view target = request_.target;
    const auto question = target.find('?');
    path_ = target.substr(0, question);
    if (question != std::string_view::npos) query_ = parse_query(target.substr(question + 1));
}

std::string_view RequestContext::param(std::string_view name) const {
    const auto it = params_.find(name);
    return it == params_.end() ? std::string_view{} : std::string_view{it->second};
}

std::optional<std::string_view> RequestContext::query(std::string_view name) const {
    const auto it = query_.find(name);
    if (it == query_.end()) return std::nullopt;
    return std::string_view{it->second};
}

std::optional<std::string_view> RequestContext::header(std::string_view name) const {
    for (const auto& [key, value] : request_.headers) {
        if (iequals(key, name)) return std::string_view{value};
    }
    return std::nullopt;
}

const Body& RequestContext::body_fields() const {
    if (!body_fields_) throw std::logic_error("this route declares no body");
    return *body_fields_;
}

Result<const nlohmann::json*> RequestContext::json() {
    if (!json_) {
        auto parsed = nlohmann::json::parse(request_.body, nullptr, /*allow_exceptions=*/false);
        if (parsed.is_discarded()) {
            json_.emplace(make_error("invalid_json", request_.body.empty()
                                                          ? "the request needs a JSON body"
                                                          : "the request body is not valid JSON"));
        } else {
            json_.emplace(std::move(parsed));
        }
    }
    if (!json_->ok()) return json_->error();
    return &json_->value();
}

}  // namespace armd::api
