#pragma once
// A bench's "--flag value" pairs, walked the same way in every bench.
#include <functional>
#include <stdexcept>
#include <string>

namespace bench {

// Calls set(flag, value) for each pair; `set` returns false for a flag it does not know. A flag
// without its value, or an unknown one, throws std::invalid_argument for the bench's main to report.
inline void for_each_flag(int argc, char** argv,
                          const std::function<bool(const std::string& flag, const std::string& value)>& set) {
    for (int i = 1; i < argc; i += 2) {
        const std::string flag = argv[i];
        if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
        if (!set(flag, argv[i + 1])) throw std::invalid_argument("unknown flag " + flag);
    }
}

}  // namespace bench
