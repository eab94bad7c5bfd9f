#pragma once
// A small command-line parser: `--name value...` options of fixed arity, flags, positionals.
// Tokens like "-90" are numbers, not options, so negative angles need no escaping.
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "app/subcommands.hpp"
#include "common/result.hpp"

namespace armd::app {

struct OptionSpec {
    std::string_view name;   // with the leading "--"
    int values = 0;          // 0: a flag
};

struct ParsedArgs {
    std::vector<std::string_view> positionals;
    std::map<std::string, std::vector<std::string_view>, std::less<>> options;

    bool has(std::string_view name) const { return options.contains(name); }
    // The single value of an option; only for options declared with one value.
    std::string_view value(std::string_view name) const { return options.find(name)->second[0]; }
};

// Error code "usage".
Result<ParsedArgs> parse_args(Args args, std::span<const OptionSpec> specs);

// A finite decimal number; `what` names it in the error. Error code "usage".
Result<double> parse_number(std::string_view text, std::string_view what);

// Parses every token as a number. Error code "usage".
Result<std::vector<double>> parse_numbers(std::span<const std::string_view> texts,
                                          std::string_view what);

}  // namespace armd::app
