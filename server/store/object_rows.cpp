#include "store/object_rows.hpp"

#include <nlohmann/json.hpp>

#include "store/sql_filter.hpp"

namespace armd::store {

SortedObject read_object(const Statement& row) {
    SortedObject object;
    object.id = row.column_int64(0);
    object.job_id = row.column_int64(1);
    object.time = from_us(row.column_int64(2));
    object.mode = static_cast<int>(row.column_int64(3));
    // The column is written by samples_to_json and guarded by a json_valid CHECK.
    object.raw_samples = nlohmann::json::parse(row.column_text(4)).get<std::vector<int>>();
    object.distance_m = row.column_double(5) / mm_per_m;
    object.height_m = row.column_double(6) / mm_per_m;
    object.height_class = parse_height_class(row.column_text(7)).value_or(HeightClass::unknown);
    object.confidence = row.column_double(8);
    object.destination = row.column_text(9);
    object.cycle_time_s = row.column_double(10);
    object.outcome = parse_outcome(row.column_text(11)).value_or(Outcome::flagged);
    return object;
}

std::string samples_to_json(const std::vector<int>& samples) {
    return nlohmann::json(samples).dump();
}

}  // namespace armd::store
