#include "sorting/sort_mode.hpp"

namespace armd::sorting {

std::optional<SortMode> sort_mode_from_int(int mode) {
    if (mode < 1 || mode > 3) return std::nullopt;
    return static_cast<SortMode>(mode);
}

}  // namespace armd::sorting
