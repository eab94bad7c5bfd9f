#pragma once
// "Sorting correct", against the simulator's ground truth (GET /api/sim) after the last job
// stopped. Mode 2 sends short objects to bucket_left (the left bin) and tall ones to
// bucket_right (tests/sorting/sorting_modes_test.cpp); the true class of an object is the
// server's own rule on its true height, with the thresholds of GET /api/poses. The feeder puts
// the next object down only once the last was let go, so the objects in the bins, in id order,
// are the placed rows in id order: each pair must agree on class and height (within 5 mm, as
// the sorting test allows), and nothing may lie anywhere but a bin or the sorting area.
#include <string>

#include "http_client.hpp"

namespace bench {

struct SortCheck {
    int placed_rows = 0;
    int dropped_rows = 0;    // missed grasps, retried: not sorted, not wrong
    int flagged_rows = 0;
    int in_bins = 0;         // objects the truth has in a bin
    int matched = 0;         // placed rows whose object is in the right bin, same class and height
    int misplaced = 0;       // objects on the table, a slot or still held
    std::string first_problem;

    bool correct() const {
        return placed_rows > 0 && matched == placed_rows && in_bins == placed_rows && misplaced == 0 && flagged_rows == 0;
    }
};

SortCheck check_sorting(HttpClient& http);

}  // namespace bench
