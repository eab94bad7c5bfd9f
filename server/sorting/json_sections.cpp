#include "sorting/json_sections.hpp"

#include <optional>

namespace armd::sorting {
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

}  // namespace armd::sorting
