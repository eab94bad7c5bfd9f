#pragma once
// Request path → file inside the web root, as a pure function so every traversal trick can be
// unit-tested without a server. The check that matters is the last one: the resolved, canonical
// path must lie inside the canonical root; the earlier rejections give clear 400s and keep odd
// names (encoded separators, invalid UTF-8) from ever reaching the file system.
#include <filesystem>
#include <string>
#include <string_view>

#include "common/result.hpp"

namespace armd::api {

// %XX decoding; a '%' not followed by two hex digits is an error (bad_request).
Result<std::string> percent_decode(std::string_view encoded);

// True if `bytes` is well-formed UTF-8: no overlong forms, surrogates or code points > U+10FFFF.
bool valid_utf8(std::string_view bytes);

// `url_path` is the request path without query, still encoded, starting with '/'. `canonical_root`
// must already be canonical (StaticFiles does that once). A path ending in '/' or naming a
// directory serves its index.html. Errors: bad_request (malformed or traversal attempt),
// not_found (no such file, or it resolves outside the root, e.g. through a symlink).
Result<std::filesystem::path> resolve_static_path(const std::filesystem::path& canonical_root,
                                                  std::string_view url_path);

}  // namespace armd::api
