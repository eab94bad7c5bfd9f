#include "app/cli_args.hpp"

#include <charconv>
#include <cmath>

namespace armd::app {

namespace {

bool is_option(std::string_view token) { return token.starts_with("--") || token == "-h"; }

}  // namespace

Result<ParsedArgs> parse_args(Args args, std::span<const OptionSpec> specs) {
    ParsedArgs parsed;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view token = args[i] == "-h" ? "--help" : args[i];
        if (!is_option(token)) {
            parsed.positionals.push_back(token);
            continue;
        }
        const OptionSpec* spec = nullptr;
        for (const OptionSpec& s : specs) {
            if (s.name == token) spec = &s;
        }
        if (spec == nullptr) return make_error("usage", "unknown option " + std::string(token));
        if (parsed.has(token)) return make_error("usage", std::string(token) + " given twice");
        const auto count = static_cast<std::size_t>(spec->values);
        if (count > 0 && i + count >= args.size()) {
            return make_error("usage", std::string(token) + " needs " + std::to_string(count) +
                                           (count == 1 ? " value" : " values"));
        }
        std::vector<std::string_view> values(args.begin() + static_cast<std::ptrdiff_t>(i + 1),
                                             args.begin() +
                                                 static_cast<std::ptrdiff_t>(i + 1 + count));
        parsed.options.emplace(std::string(token), std::move(values));
        i += count;
    }
    return parsed;
}

Result<double> parse_number(std::string_view text, std::string_view what) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
        return make_error("usage", std::string(what) + ": '" + std::string(text) +
                                       "' is not a number");
    }
    return value;
}

Result<std::vector<double>> parse_numbers(std::span<const std::string_view> texts,
                                          std::string_view what) {
    std::vector<double> out;
    for (std::string_view t : texts) {
        const auto v = parse_number(t, what);
        if (!v.ok()) return v.error();
        out.push_back(v.value());
    }
    return out;
}

}  // namespace armd::app
