#include "common/config_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

namespace armd {
namespace {

struct Span {
    std::size_t begin = 0;
    std::size_t end = 0;
};

// A scanner over already-valid JSON (the caller parses the document first), so it only has to
// find where values begin and end.
class Scanner {
public:
    explicit Scanner(std::string_view text) : t_(text) {}

    void skip_ws() {
        while (p_ < t_.size() && (t_[p_] == ' ' || t_[p_] == '\n' || t_[p_] == '\r' || t_[p_] == '\t')) ++p_;
    }
    bool eat(char c) {
        skip_ws();
        if (p_ < t_.size() && t_[p_] == c) {
            ++p_;
            return true;
        }
        return false;
    }
    std::string_view string() {
        const std::size_t start = ++p_;
        while (t_[p_] != '"') p_ += t_[p_] == '\\' ? 2 : 1;
        return t_.substr(start, p_++ - start);
    }
    Span value() {
        skip_ws();
        const std::size_t begin = p_;
        int depth = 0;
        do {
            const char c = t_[p_];
            if (c == '"') {
                string();
                continue;
            }
            if (c == '{' || c == '[') ++depth;
            if (c == '}' || c == ']') --depth;
            ++p_;
        } while (depth > 0 || (p_ < t_.size() && depth == 0 && !ends_scalar()));
        return {begin, p_};
    }
    std::size_t position() const { return p_; }

private:
    bool ends_scalar() const {
        const char c = t_[p_];
        return c == ',' || c == '}' || c == ']' || c == ' ' || c == '\n' || c == '\r' || c == '\t';
    }

    std::string_view t_;
    std::size_t p_ = 0;
};

std::string layout(const nlohmann::ordered_json& value) {
    if (!value.is_object() || value.empty()) return value.dump();
    std::string out = "{";
    bool first = true;
    for (const auto& [key, member] : value.items()) {
        out += first ? "\n    " : ",\n    ";
        out += nlohmann::ordered_json(key).dump() + ": " + member.dump();
        first = false;
    }
    return out + "\n  }";
}

Status unwritable(const std::string& what, const std::filesystem::path& file) {
    return make_error("config_unwritable", what + " " + file.string() + ": " + std::strerror(errno));
}

}  // namespace

Result<std::string> replace_section(std::string_view document, std::string_view key,
                                    const nlohmann::ordered_json& value) {
    const auto parsed = nlohmann::json::parse(document, nullptr, false);
    if (parsed.is_discarded() || !parsed.is_object())
        return make_error("config_syntax", "the config file is not a JSON object");
    Scanner s(document);
    s.eat('{');
    std::optional<Span> found;
    std::size_t last_value_end = s.position();
    while (!s.eat('}')) {
        s.eat(',');
        s.skip_ws();
        const std::string_view name = s.string();
        s.eat(':');
        const Span span = s.value();
        if (name == key) found = span;
        last_value_end = span.end;
    }
    std::string out(document);
    const std::string text = layout(value);
    if (found) return out.replace(found->begin, found->end - found->begin, text);
    const std::string member = "\"" + std::string(key) + "\": " + text;
    const bool empty = parsed.empty();
    return out.insert(last_value_end, (empty ? "\n  " : ",\n  ") + member + (empty ? "\n" : ""));
}

Result<std::string> read_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return make_error("config_unreadable", "cannot read " + file.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The old file's mode and owner, so that saving as root does not hand an operator's 0600 config
// to root, nor make it readable by others.
Status write_atomically(const std::filesystem::path& file, const std::string& text) {
    struct stat old {};
    const bool existed = ::stat(file.c_str(), &old) == 0;
    const std::filesystem::path temp = file.string() + ".tmp" + std::to_string(::getpid());
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0) return unwritable("cannot create", temp);
    auto fail = [&](const std::string& what) {
        const Status error = unwritable(what, temp);
        ::close(fd);
        ::unlink(temp.c_str());
        return error;
    };
    if (existed && ::fchown(fd, old.st_uid, old.st_gid) != 0) return fail("cannot keep the owner of");
    if (::fchmod(fd, existed ? old.st_mode & 07777 : 0644) != 0) return fail("cannot keep the mode of");
    for (std::size_t done = 0; done < text.size();) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return fail("cannot write");
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) return fail("cannot flush");
    ::close(fd);
    if (::rename(temp.c_str(), file.c_str()) != 0) {
        const Status error = unwritable("cannot replace", file);
        ::unlink(temp.c_str());
        return error;
    }
    return Ok{};
}

Status save_section(const std::filesystem::path& file, std::string_view key, const nlohmann::ordered_json& value) {
    auto text = read_text(file);
    if (!text) return text.error();
    auto replaced = replace_section(*text, key, value);
    if (!replaced) return replaced.error();
    return write_atomically(file, *replaced);
}

}  // namespace armd
