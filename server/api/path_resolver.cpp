#include "api/path_resolver.hpp"

#include <algorithm>
#include <system_error>

namespace armd::api {
namespace {

namespace fs = std::filesystem;

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

Error bad_path(std::string message) { return make_error("bad_request", std::move(message)); }
Error missing() { return make_error("not_found", "no such file"); }

// Segments after decoding; "." and ".." are refused outright rather than normalised, so no
// later step has to reason about them.
Result<fs::path> relative_from_segments(std::string_view decoded) {
    fs::path relative;
    while (!decoded.empty()) {
        const auto slash = decoded.find('/');
        const auto segment = decoded.substr(0, slash);
        decoded = slash == std::string_view::npos ? std::string_view{} : decoded.substr(slash + 1);
        if (segment.empty()) continue;
        if (segment == "." || segment == "..") return bad_path("dot segments are not allowed");
        relative /= fs::path(std::string(segment));
    }
    return relative;
}

bool inside(const fs::path& root, const fs::path& candidate) {
    const auto [root_end, candidate_it] = std::mismatch(root.begin(), root.end(),
                                                        candidate.begin(), candidate.end());
    return root_end == root.end();
}

// Follows every symlink; the file must exist and stay under the root.
Result<fs::path> canonical_inside(const fs::path& root, const fs::path& joined) {
    std::error_code ec;
    const fs::path real = fs::canonical(joined, ec);
    if (ec || !inside(root, real)) return missing();
    return real;
}

}  // namespace

Result<std::string> percent_decode(std::string_view encoded) {
    std::string out;
    out.reserve(encoded.size());
    for (std::size_t i = 0; i < encoded.size(); ++i) {
        if (encoded[i] != '%') {
            out += encoded[i];
            continue;
        }
        if (i + 2 >= encoded.size()) return bad_path("malformed percent escape");
        const int hi = hex_value(encoded[i + 1]);
        const int lo = hex_value(encoded[i + 2]);
        if (hi < 0 || lo < 0) return bad_path("malformed percent escape");
        out += static_cast<char>(hi * 16 + lo);
        i += 2;
    }
    return out;
}

bool valid_utf8(std::string_view bytes) {
    std::size_t i = 0;
    while (i < bytes.size()) {
        const auto lead = static_cast<unsigned char>(bytes[i]);
        std::size_t length = 0;
        char32_t code = 0;
        char32_t minimum = 0;
        if (lead < 0x80) {
            ++i;
            continue;
        } else if ((lead & 0xE0) == 0xC0) {
            length = 2, code = lead & 0x1F, minimum = 0x80;
        } else if ((lead & 0xF0) == 0xE0) {
            length = 3, code = lead & 0x0F, minimum = 0x800;
        } else if ((lead & 0xF8) == 0xF0) {
            length = 4, code = lead & 0x07, minimum = 0x10000;
        } else {
            return false;
        }
        if (i + length > bytes.size()) return false;
        for (std::size_t k = 1; k < length; ++k) {
            const auto next = static_cast<unsigned char>(bytes[i + k]);
            if ((next & 0xC0) != 0x80) return false;
            code = (code << 6) | (next & 0x3F);
        }
        if (code < minimum || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
        i += length;
    }
    return true;
}

Result<fs::path> resolve_static_path(const fs::path& canonical_root, std::string_view url_path) {
    if (url_path.empty() || url_path.front() != '/') return bad_path("the path must start with '/'");
    if (url_path.find('\\') != std::string_view::npos) return bad_path("backslashes are not allowed");
    auto decoded = percent_decode(url_path);
    if (!decoded) return decoded.error();
    const std::string& text = decoded.value();
    // Checked after decoding so "%2F", "%5C" and "%00" cannot smuggle a separator or a NUL, and
    // a double-encoded "%252e" stays the literal name "%2e", which is harmless.
    if (text.find('\0') != std::string::npos) return bad_path("NUL is not allowed");
    if (text.find('\\') != std::string::npos) return bad_path("backslashes are not allowed");
    if (std::count(text.begin(), text.end(), '/') !=
        std::count(url_path.begin(), url_path.end(), '/')) {
        return bad_path("encoded '/' is not allowed");
    }
    if (!valid_utf8(text)) return bad_path("the path is not valid UTF-8");

    auto relative = relative_from_segments(text);
    if (!relative) return relative.error();
    fs::path joined = canonical_root / relative.value();
    std::error_code ec;
    if (text.back() == '/' || fs::is_directory(joined, ec)) joined /= "index.html";

    auto real = canonical_inside(canonical_root, joined);
    if (!real) return real.error();
    if (!fs::is_regular_file(real.value(), ec)) return missing();
    return real;
}

}  // namespace armd::api
