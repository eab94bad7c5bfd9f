#pragma once
// One line per event on stderr, as key=value pairs, so logs stay greppable and machine-readable
// without a logging framework. Not thread-safe by design beyond a single write per line: the
// server runs on one io_context thread.
#include <concepts>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>

namespace armd::log {

enum class Level { debug, info, warn, error };

// A key with its value already rendered; numbers and strings convert implicitly so call sites
// read like `log::info("http.listen", {{"port", 8080}})`.
struct Field {
    std::string_view key;
    std::string value;

    Field(std::string_view k, std::string_view v) : key(k), value(v) {}
    Field(std::string_view k, const char* v) : key(k), value(v) {}
    Field(std::string_view k, const std::string& v) : key(k), value(v) {}
    template <typename T>
        requires std::integral<T> || std::floating_point<T>
    Field(std::string_view k, T v) : key(k), value(render(v)) {}

private:
    template <typename T>
    static std::string render(T v) {
        if constexpr (std::same_as<T, bool>) {
            return v ? "true" : "false";
        } else {
            return std::to_string(v);
        }
    }
};

void set_level(Level level);
Level level();
// Replaces stderr as the destination (tests capture lines); an empty function restores stderr.
void set_sink(std::function<void(std::string_view line)> sink);

// The rendered line: `level=info event=http.listen port=8080`, values quoted when they contain
// spaces, quotes, '=' or control characters.
std::string format(Level level, std::string_view event, std::initializer_list<Field> fields);
void write(Level level, std::string_view event, std::initializer_list<Field> fields);

inline void debug(std::string_view event, std::initializer_list<Field> fields = {}) {
    write(Level::debug, event, fields);
}
inline void info(std::string_view event, std::initializer_list<Field> fields = {}) {
    write(Level::info, event, fields);
}
inline void warn(std::string_view event, std::initializer_list<Field> fields = {}) {
    write(Level::warn, event, fields);
}
inline void error(std::string_view event, std::initializer_list<Field> fields = {}) {
    write(Level::error, event, fields);
}

}  // namespace armd::log
