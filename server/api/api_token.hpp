#pragma once
// The one API token: created at first start, kept in a file only its owner can read, presented
// by clients as `X-Api-Key: <token>` or `Authorization: Bearer <token>`.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "common/result.hpp"

namespace armd::api {

// Reads the token from `file`, or creates it (32 random bytes as 64 hex digits, mode 0600,
// O_EXCL so an existing file is never overwritten) and calls `on_created` once with it so the
// operator sees it. Refuses (bad_token_file) a file that group or others may read or write, or
// that is not a regular file: a token others can read is no secret.
Result<std::string> load_or_create_token(
    const std::filesystem::path& file,
    const std::function<void(std::string_view token)>& on_created);

// Reads an existing token file, with the same refusals; armd token prints it again.
Result<std::string> read_token(const std::filesystem::path& file);

// 64 hex digits from /dev/urandom.
Result<std::string> generate_token();

// Compares in time that depends only on `expected`'s length, not on where `presented` differs.
bool token_equals(std::string_view presented, std::string_view expected);

// The token a request presents in its headers (never the query string); nullopt if none.
std::optional<std::string_view> presented_token(std::optional<std::string_view> x_api_key,
                                                std::optional<std::string_view> authorization);

}  // namespace armd::api
