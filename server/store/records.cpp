#include "store/records.hpp"

#include <array>
#include <utility>

namespace armd::store {

namespace {

template <typename Enum, std::size_t N>
using Names = std::array<std::pair<Enum, std::string_view>, N>;

constexpr Names<JobStatus, 6> job_status_names{{
    {JobStatus::running, "running"},
    {JobStatus::completed, "completed"},
    {JobStatus::stopped, "stopped"},
    {JobStatus::aborted, "aborted"},
    {JobStatus::error, "error"},
    {JobStatus::interrupted, "interrupted"},
}};

constexpr Names<HeightClass, 3> height_class_names{{
    {HeightClass::short_object, "short"},
    {HeightClass::tall_object, "tall"},
    {HeightClass::unknown, "unknown"},
}};

constexpr Names<Outcome, 3> outcome_names{{
    {Outcome::placed, "placed"},
    {Outcome::dropped, "dropped"},
    {Outcome::flagged, "flagged"},
}};

template <typename Enum, std::size_t N>
std::string_view name_of(const Names<Enum, N>& names, Enum value) {
    for (const auto& [candidate, name] : names) {
        if (candidate == value) return name;
    }
    return {};
}

template <typename Enum, std::size_t N>
std::optional<Enum> value_of(const Names<Enum, N>& names, std::string_view text) {
    for (const auto& [value, name] : names) {
        if (name == text) return value;
    }
    return std::nullopt;
}

}  // namespace

std::string_view to_string(JobStatus status) { return name_of(job_status_names, status); }
std::string_view to_string(HeightClass height_class) {
    return name_of(height_class_names, height_class);
}
std::string_view to_string(Outcome outcome) { return name_of(outcome_names, outcome); }

std::optional<JobStatus> parse_job_status(std::string_view text) {
    return value_of(job_status_names, text);
}
std::optional<HeightClass> parse_height_class(std::string_view text) {
    return value_of(height_class_names, text);
}
std::optional<Outcome> parse_outcome(std::string_view text) {
    return value_of(outcome_names, text);
}

void JobCounts::add(Outcome outcome, HeightClass height_class) {
    if (outcome == Outcome::dropped) ++dropped;
    else if (outcome == Outcome::flagged || height_class == HeightClass::unknown) ++flagged;
    else if (height_class == HeightClass::short_object) ++short_placed;
    else ++tall_placed;
}

}  // namespace armd::store
