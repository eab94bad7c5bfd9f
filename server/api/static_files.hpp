#pragma once
// The operator page: files under a web root with MIME types, ETags and cache headers.
#include <filesystem>
#include <optional>
#include <string_view>

#include "api/response.hpp"
#include "common/result.hpp"

namespace armd::api {

class StaticFiles {
public:
    // Refuses a root that does not exist or is not a directory.
    static Result<StaticFiles> open(const std::filesystem::path& web_root);

    // GET or HEAD of `url_path` (encoded, without query). The body is always filled; the session
    // drops it for HEAD but keeps Content-Length.
    Response serve(std::string_view url_path, std::optional<std::string_view> if_none_match) const;

    const std::filesystem::path& root() const { return root_; }

private:
    explicit StaticFiles(std::filesystem::path canonical_root) : root_(std::move(canonical_root)) {}
    std::filesystem::path root_;
};

// Exposed for tests: the Content-Type for a file name, and whether its name carries a content
// hash (`app.3f9a2c1b.js`, `index-BkP3x9aZ.js`) and so may be cached for a year.
std::string_view mime_type(const std::filesystem::path& file);
bool is_hashed_asset(const std::filesystem::path& file);
// True if an If-None-Match header value matches `etag` (lists, weak validators and "*").
bool etag_matches(std::string_view if_none_match, std::string_view etag);

}  // namespace armd::api
