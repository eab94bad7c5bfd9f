#include "store/sort_modes.hpp"

namespace armd::store {

const SortModeInfo* find_sort_mode(int number) {
    for (const auto& mode : kSortModes) {
        if (mode.number == number) return &mode;
    }
    return nullptr;
}

std::string sort_mode_numbers() {
    std::string out;
    for (std::size_t i = 0; i < kSortModes.size(); ++i) {
        if (i > 0) out += i + 1 == kSortModes.size() ? " or " : ", ";
        out += std::to_string(kSortModes[i].number);
    }
    return out;
}

std::string_view destination_for(const SortModeInfo& mode, HeightClass height_class) {
    return height_class == HeightClass::tall_object ? mode.tall_destination : mode.short_destination;
}

std::string_view to_string(Placement placement) { return placement == Placement::drop ? "drop" : "slot"; }

}  // namespace armd::store
