#include "store/objects.hpp"

#include <cmath>
#include <string>

#include "store/cells.hpp"
#include "store/jobs.hpp"
#include "store/object_rows.hpp"
#include "store/sql_filter.hpp"

namespace armd::store {

namespace {

Error invalid_object(std::string_view why) {
    return make_error("invalid_object", std::string(why));
}

Status check_fields(const SortedObject& object) {
    if (!std::isfinite(object.distance_m) || !std::isfinite(object.height_m)) {
        return invalid_object("distance and height must be finite");
    }
    if (!(object.confidence >= 0 && object.confidence <= 1)) {
        return invalid_object("confidence must be within 0..1");
    }
    if (!(object.cycle_time_s >= 0)) return invalid_object("cycle_time must not be negative");
    return Ok{};
}

Status check_job(Database& db, const SortedObject& object) {
    auto job = get_job(db, object.job_id);
    if (!job) return job.error();
    if (job->status != JobStatus::running) {
        return make_error("job_not_running", "job " + std::to_string(object.job_id) +
                                                 " is " + std::string(to_string(job->status)));
    }
    if (job->mode != object.mode) {
        return invalid_object("mode " + std::to_string(object.mode) + " differs from job " +
                              std::to_string(object.job_id) + "'s mode " +
                              std::to_string(job->mode));
    }
    return Ok{};
}

// Within the caller's transaction.
Result<std::int64_t> insert_object(Database& db, const SortedObject& object) {
    if (auto status = check_fields(object); !status) return status.error();
    if (auto status = check_job(db, object); !status) return status.error();
    const double height_mm = object.height_m * mm_per_m;
    const Cell cell{object.mode, object.height_class, object.outcome, height_bin_of(height_mm)};
    auto place = take_place(db, cell, to_us(object.time), height_mm);
    if (!place) return place.error();
    auto insert = db.cached(
        "INSERT INTO objects (job_id, time_us, mode, raw_samples, distance_mm, height_mm, class, "
        "confidence, destination, cycle_time_s, outcome, height_bin, cell_rank, cell_height_sum, "
        "cell_height_sq_sum) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    if (!insert) return insert.error();
    auto bound = (*insert)->bind_all({object.job_id, to_us(object.time),
                                      std::int64_t{object.mode}, samples_to_json(object.raw_samples),
                                      object.distance_m * mm_per_m, height_mm,
                                      std::string(to_string(object.height_class)),
                                      object.confidence, object.destination, object.cycle_time_s,
                                      std::string(to_string(object.outcome)), cell.height_bin,
                                      place->rank, place->height_sum_mm, place->height_sq_sum_mm});
    if (!bound) return bound.error();
    if (auto status = (*insert)->run(); !status) return status.error();
    const std::int64_t id = db.last_insert_rowid();
    if (auto status = count_object(db, object.job_id, object.outcome, object.height_class);
        !status) {
        return status.error();
    }
    return id;
}

Result<std::vector<SortedObject>> select_page(Database& db, const ObjectQuery& query) {
    SqlWhere where = where_clause(query.filter, query.order.field);
    where.values.emplace_back(query.limit);
    where.values.emplace_back(query.offset);
    auto select = db.cached("SELECT " + std::string(object_columns) + " FROM objects" +
                            where.clause + order_clause(query.order) + " LIMIT ? OFFSET ?");
    if (!select) return select.error();
    if (auto status = (*select)->bind_all(where.values); !status) return status.error();
    std::vector<SortedObject> rows;
    for (;;) {
        auto row = (*select)->step();
        if (!row) return row.error();
        if (!*row) return rows;
        rows.push_back(read_object(**select));
    }
}

}  // namespace

Result<std::int64_t> record_object(Database& db, const SortedObject& object) {
    return record_object_and(db, object, [](std::int64_t) { return Status(Ok{}); });
}

Result<std::int64_t> record_object_and(Database& db, const SortedObject& object,
                                       const std::function<Status(std::int64_t id)>& also) {
    auto transaction = Transaction::begin(db);
    if (!transaction) return transaction.error();
    auto id = insert_object(db, object);
    if (!id) return id;
    if (auto status = also(*id); !status) return status.error();
    if (auto status = transaction->commit(); !status) return status.error();
    return id;
}

Status set_cycle_time(Database& db, std::int64_t object_id, double cycle_time_s) {
    if (!std::isfinite(cycle_time_s) || cycle_time_s < 0)
        return invalid_object("cycle time must be a non-negative number of seconds");
    auto update = db.cached("UPDATE objects SET cycle_time_s = ? WHERE id = ?");
    if (!update) return update.error();
    if (auto bound = (*update)->bind_all({cycle_time_s, object_id}); !bound) return bound.error();
    if (auto status = (*update)->run(); !status) return status.error();
    if (db.changes() == 0) return make_error("not_found", "no object " + std::to_string(object_id));
    return Ok{};
}

Status record_objects(Database& db, std::span<const SortedObject> objects) {
    auto transaction = Transaction::begin(db);
    if (!transaction) return transaction.error();
    for (const auto& object : objects) {
        if (auto id = insert_object(db, object); !id) return id.error();
    }
    return transaction->commit();
}

Result<ObjectPage> query_objects(Database& db, const ObjectQuery& query) {
    if (auto status = validate(query); !status) return status.error();
    ObjectPage page;
    if (query.limit > 0) {
        auto rows = select_page(db, query);
        if (!rows) return rows.error();
        page.rows = std::move(rows).value();
    }
    auto total = count_objects(db, query.filter);
    if (!total) return total.error();
    page.total = *total;
    return page;
}

}  // namespace armd::store
