#include "store/carried.hpp"

#include <nlohmann/json.hpp>

#include "store/objects.hpp"
#include "store/object_rows.hpp"
#include "store/sql_filter.hpp"

namespace armd::store {

namespace {

constexpr std::array<std::string_view, 3> phase_names{"picked", "carrying", "releasing"};

CarryPhase parse_phase(const std::string& text) {
    for (std::size_t i = 0; i < phase_names.size(); ++i) {
        if (phase_names[i] == text) return static_cast<CarryPhase>(i);
    }
    return CarryPhase::picked;  // the CHECK constraint admits only the names above
}

Status run(Database& db, const std::string& sql, const std::vector<SqlValue>& values = {}) {
    auto statement = db.cached(sql);
    if (!statement) return statement.error();
    if (auto bound = (*statement)->bind_all(values); !bound) return bound;
    return (*statement)->run();
}

Status set_phase(Database& db, CarryPhase from, CarryPhase to) {
    if (auto done = run(db, "UPDATE carried_object SET phase = ? WHERE phase = ?",
                        {std::string(to_string(to)), std::string(to_string(from))});
        !done)
        return done;
    if (db.changes() == 0)
        return make_error("not_carrying", "no carried object in phase " + std::string(to_string(from)));
    return Ok{};
}

CarriedObject read_carried(const Statement& row) {
    CarriedObject c;
    c.phase = parse_phase(row.column_text(0));
    c.measured.job_id = row.column_int64(1);
    c.measured.mode = static_cast<int>(row.column_int64(2));
    c.measured.time = from_us(row.column_int64(3));
    c.measured.raw_samples = nlohmann::json::parse(row.column_text(4)).get<std::vector<int>>();
    c.measured.distance_m = row.column_double(5) / mm_per_m;
    c.measured.height_m = row.column_double(6) / mm_per_m;
    c.measured.height_class = parse_height_class(row.column_text(7)).value_or(HeightClass::unknown);
    c.measured.confidence = row.column_double(8);
    if (!row.column_is_null(9)) c.placed_id = row.column_int64(9);
    if (!row.column_is_null(10)) c.release_joints_rad = nlohmann::json::parse(row.column_text(10)).get<std::array<double, 5>>();
    if (!row.column_is_null(11)) c.placed_destination = row.column_text(11);
    return c;
}

}  // namespace

std::string_view to_string(CarryPhase phase) { return phase_names[static_cast<std::size_t>(phase)]; }

Status begin_carry(Database& db, const SortedObject& measured) {
    if (measured.height_class == HeightClass::unknown)
        return make_error("invalid_object", "only an object of a known class is picked");
    if (auto done = run(db,
                        "INSERT OR REPLACE INTO carried_object (slot, job_id, phase, measured_at_us, raw_samples, "
                        "distance_mm, height_mm, class, confidence) "
                        "SELECT 1, id, 'picked', ?, ?, ?, ?, ?, ? FROM jobs WHERE id = ? AND status = 'running'",
                        {to_us(measured.time), samples_to_json(measured.raw_samples), measured.distance_m * mm_per_m,
                         measured.height_m * mm_per_m, std::string(to_string(measured.height_class)),
                         measured.confidence, measured.job_id});
        !done)
        return done;
    if (db.changes() == 0)
        return make_error("job_not_running", "job " + std::to_string(measured.job_id) + " is not running");
    return Ok{};
}

Status mark_carrying(Database& db) { return set_phase(db, CarryPhase::picked, CarryPhase::carrying); }

Result<std::int64_t> record_release(Database& db, const SortedObject& placed, const std::array<double, 5>& release_joints_rad) {
    return record_object_and(db, placed, [&](std::int64_t id) -> Status {
        if (auto done = run(db,
                            "UPDATE carried_object SET phase = 'releasing', placed_id = ?, release_joints_rad = ? "
                            "WHERE phase = 'carrying'",
                            {id, nlohmann::json(release_joints_rad).dump()});
            !done)
            return done;
        if (db.changes() == 0) return make_error("not_carrying", "no carried object in phase carrying");
        return Ok{};
    });
}

Result<std::int64_t> end_carry_with(Database& db, const SortedObject& row) {
    return record_object_and(db, row, [&](std::int64_t) { return end_carry(db); });
}

Status end_carry(Database& db) { return run(db, "DELETE FROM carried_object"); }

Result<std::optional<CarriedObject>> carried_object(Database& db) {
    auto select = db.cached(
        "SELECT c.phase, c.job_id, j.mode, c.measured_at_us, c.raw_samples, c.distance_mm, c.height_mm, c.class, "
        "c.confidence, c.placed_id, c.release_joints_rad, o.destination FROM carried_object c "
        "JOIN jobs j ON j.id = c.job_id LEFT JOIN objects o ON o.id = c.placed_id");
    if (!select) return select.error();
    auto row = (*select)->step();
    if (!row) return row.error();
    if (!*row) return std::optional<CarriedObject>{};
    return std::optional<CarriedObject>{read_carried(**select)};
}

}  // namespace armd::store
