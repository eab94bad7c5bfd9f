#include "api/static_files.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <system_error>

#include "api/path_resolver.hpp"

namespace armd::api {
namespace {

namespace fs = std::filesystem;

struct Mime {
    std::string_view extension;
    std::string_view type;
};

constexpr std::array kMimeTypes{
    Mime{".html", "text/html; charset=utf-8"},
    Mime{".htm", "text/html; charset=utf-8"},
    Mime{".css", "text/css; charset=utf-8"},
    Mime{".js", "text/javascript; charset=utf-8"},
    Mime{".mjs", "text/javascript; charset=utf-8"},
    Mime{".json", "application/json"},
    Mime{".map", "application/json"},
    Mime{".txt", "text/plain; charset=utf-8"},
    Mime{".csv", "text/csv; charset=utf-8"},
    Mime{".xml", "application/xml"},
    Mime{".svg", "image/svg+xml"},
    Mime{".png", "image/png"},
    Mime{".jpg", "image/jpeg"},
    Mime{".jpeg", "image/jpeg"},
    Mime{".gif", "image/gif"},
    Mime{".webp", "image/webp"},
    Mime{".ico", "image/x-icon"},
    Mime{".woff", "font/woff"},
    Mime{".woff2", "font/woff2"},
    Mime{".ttf", "font/ttf"},
    Mime{".wasm", "application/wasm"},
    Mime{".glb", "model/gltf-binary"},
    Mime{".gltf", "model/gltf+json"},
};

std::string lower(std::string text) {
    std::ranges::transform(text, text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
}

// Size and modification time change whenever the file does; that is all a validator needs.
std::string make_etag(std::uintmax_t size, fs::file_time_type mtime) {
    const auto ticks = mtime.time_since_epoch().count();
    char buf[64];
    std::snprintf(buf, sizeof buf, "\"%jx-%llx\"", size, static_cast<unsigned long long>(ticks));
    return buf;
}

std::string_view cache_control(const fs::path& file) {
    // Pages and unhashed assets revalidate every time (cheap with the ETag); hashed assets never
    // change under their name.
    return is_hashed_asset(file) ? "public, max-age=31536000, immutable" : "no-cache";
}

bool read_file(const fs::path& file, std::string& out) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return false;
    out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return !in.bad();
}

bool hash_like(std::string_view part) {
    if (part.size() < 8) return false;
    const bool allowed = std::ranges::all_of(part, [](unsigned char c) {
        return std::isalnum(c) || c == '_';
    });
    return allowed && std::ranges::any_of(part, [](unsigned char c) { return std::isdigit(c); });
}

}  // namespace

Result<StaticFiles> StaticFiles::open(const fs::path& web_root) {
    std::error_code ec;
    auto root = fs::canonical(web_root, ec);
    if (ec || !fs::is_directory(root, ec)) {
        return make_error("bad_config", "web root " + web_root.string() + " is not a directory");
    }
    return StaticFiles(std::move(root));
}

Response StaticFiles::serve(std::string_view url_path,
                            std::optional<std::string_view> if_none_match) const {
    auto file = resolve_static_path(root_, url_path);
    if (!file) return error_response(file.error());
    std::error_code ec;
    const auto size = fs::file_size(file.value(), ec);
    const auto mtime = fs::last_write_time(file.value(), ec);
    if (ec) return error_response(404, "not_found", "no such file");

    Response response;
    const std::string etag = make_etag(size, mtime);
    response.set_header("ETag", etag);
    response.set_header("Cache-Control", std::string(cache_control(file.value())));
    if (if_none_match && etag_matches(*if_none_match, etag)) {
        response.status = 304;
        response.content_type.clear();
        return response;
    }
    if (!read_file(file.value(), response.body)) {
        return error_response(500, "internal", "the file could not be read");
    }
    response.content_type = std::string(mime_type(file.value()));
    return response;
}

std::string_view mime_type(const fs::path& file) {
    const std::string extension = lower(file.extension().string());
    for (const auto& mime : kMimeTypes) {
        if (mime.extension == extension) return mime.type;
    }
    return "application/octet-stream";
}

bool is_hashed_asset(const fs::path& file) {
    const std::string stem = file.stem().string();
    const auto separator = stem.find_last_of(".-");
    return separator != std::string::npos && hash_like(std::string_view(stem).substr(separator + 1));
}

bool etag_matches(std::string_view if_none_match, std::string_view etag) {
    while (!if_none_match.empty()) {
        const auto comma = if_none_match.find(',');
        auto candidate = if_none_match.substr(0, comma);
        if_none_match = comma == std::string_view::npos ? std::string_view{}
                                                        : if_none_match.substr(comma + 1);
        while (!candidate.empty() && candidate.front() == ' ') candidate.remove_prefix(1);
        while (!candidate.empty() && candidate.back() == ' ') candidate.remove_suffix(1);
        if (candidate.starts_with("W/")) candidate.remove_prefix(2);
        if (candidate == "*" || candidate == etag) return true;
    }
    return false;
}

}  // namespace armd::api
