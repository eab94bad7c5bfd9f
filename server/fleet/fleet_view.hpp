#pragma once
// The plant's view of its cells (docs/fleet.md "Plant view"), made only from the messages the
// broker delivers under `<prefix>/<cell>/`: no clock of its own and no I/O, so every rule (which
// message wins, how repeats are dropped, what the rate counts) is tested without a broker.
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "common/result.hpp"

namespace armd::fleet {

// When a message arrived. The rate's window runs on the steady clock, which never jumps; people
// read the wall clock's.
struct Instant {
    std::chrono::steady_clock::time_point steady;
    std::chrono::system_clock::time_point wall;

    static Instant now();
};

// The `counts` topic's members, in the order the table shows them.
inline constexpr std::array<std::string_view, 5> kCountNames = {"short", "tall", "flagged", "dropped", "sorted"};
using Counts = std::array<std::int64_t, kCountNames.size()>;

struct JobSummary {
    std::int64_t id = 0;
    std::int64_t mode = 0;
    std::string status;
    std::optional<std::string> step;  // live jobs only

    bool operator==(const JobSummary&) const = default;
};

enum class Presence { unknown, online, offline };

struct CellRow {
    std::string cell = {};
    Presence presence = Presence::unknown;  // unknown until its `online` topic arrives
    std::optional<std::string> link = {};   // the cell's link to its arm, from its status
    std::optional<JobSummary> job = {};     // the current or last job
    std::int64_t objects_per_minute = 0;    // distinct objects that arrived in the last 60 s
    std::optional<Counts> counts = {};      // the cell's whole history
    std::optional<std::string> page_url = {};
    std::chrono::system_clock::time_point last_seen = {};  // the latest message of this cell

    bool operator==(const CellRow&) const = default;
};

class FleetView {
public:
    static constexpr std::chrono::seconds kRateWindow{60};
    // Objects remembered per cell for dropping repeats. A repeat is a message the cell sent again
    // after a reconnection because its PUBACK was lost, so it is one of the at most 32 the cell
    // had in flight (mqtt_link.cpp): always among the last few hundred objects counted.
    static constexpr std::size_t kRememberedObjects = 4096;

    explicit FleetView(std::string topic_prefix);

    // The patterns to subscribe to: every cell's topics this view reads.
    std::vector<std::string> subscriptions() const;

    // One message as delivered. A topic this view does not read and an empty payload (a retained
    // message being cleared) change nothing. Error "bad_message" naming the topic when the payload
    // is not that topic's shape; the view is then unchanged.
    Status apply(std::string_view topic, std::string_view payload, const Instant& at);

    // Every cell heard of, by name, with its rate as of `now`.
    std::vector<CellRow> rows(std::chrono::steady_clock::time_point now) const;

private:
    struct Cell {
        CellRow row;
        std::deque<std::chrono::steady_clock::time_point> arrivals;  // counted objects, in the window
        std::deque<std::int64_t> remembered;                          // counted object ids, oldest first
        std::unordered_set<std::int64_t> seen;                        // the same ids, to look up
    };

    Cell& cell(std::string_view name);
    void count_object(Cell& cell, std::int64_t id, std::chrono::steady_clock::time_point at);

    std::string prefix_;
    std::map<std::string, Cell, std::less<>> cells_;
};

}  // namespace armd::fleet
