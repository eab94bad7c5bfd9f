#include "common/resource_path.hpp"

#include <system_error>

namespace armd {

namespace {

// /proc/self/exe rather than argv[0]: a program started through PATH or a symlink still finds
// its own prefix.
std::filesystem::path install_prefix() {
    std::error_code error;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) return {};
    const auto bin = exe.parent_path();
    if (bin.filename() != "bin") return {};
    return bin.parent_path();
}

}  // namespace

std::filesystem::path resource_path(const std::filesystem::path& installed, const std::filesystem::path& in_source) {
    if (const auto prefix = install_prefix(); !prefix.empty()) {
        std::error_code error;
        if (auto candidate = prefix / installed; std::filesystem::exists(candidate, error)) return candidate;
    }
    return in_source;
}

}  // namespace armd
