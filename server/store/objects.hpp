#pragma once
// The objects table: recording sorted objects and reading them back a page at a time.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "common/result.hpp"
#include "store/database.hpp"
#include "store/filter.hpp"
#include "store/records.hpp"

namespace armd::store {

struct ObjectPage {
    std::vector<SortedObject> rows;
    std::int64_t total = 0;  // every object the filter matches, not just this page
};

// One transaction: the row, its rank, and its job's counts, so counts always match rows.
// The job must exist, be running, and have the object's mode. Returns the new id.
Result<std::int64_t> record_object(Database& db, const SortedObject& object);
// As record_object, and `also` (given the new id) in the same transaction: a change that must
// never be seen without the row, nor the row without it. An error from `also` writes neither.
Result<std::int64_t> record_object_and(Database& db, const SortedObject& object,
                                       const std::function<Status(std::int64_t id)>& also);
// Sets the cycle time of an object recorded before its cycle ended (error "not_found" if no row).
Status set_cycle_time(Database& db, std::int64_t object_id, double cycle_time_s);
// As record_object for many objects in one transaction (imports, the bench's setup).
Status record_objects(Database& db, std::span<const SortedObject> objects);

Result<ObjectPage> query_objects(Database& db, const ObjectQuery& query);

}  // namespace armd::store
