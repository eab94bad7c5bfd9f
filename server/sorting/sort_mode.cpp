#include "sorting/sort_mode.hpp"

namespace armd::sorting {

std::optional<SortMode> sort_mode_from_int(int mode) {
    if (!store::find_sort_mode(mode)) return std::nullopt;
    return static_cast<SortMode>(mode);
}

const store::SortModeInfo& info(SortMode mode) { return *store::find_sort_mode(to_int(mode)); }

}  // namespace armd::sorting
