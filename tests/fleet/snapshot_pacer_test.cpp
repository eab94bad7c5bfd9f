// The plant view's outputs are handed a snapshot at most once per interval, only when it changed,
// and a change held back by the interval still goes out. Waits run the io_context until the
// hand-over happens, with a deadline; nothing sleeps.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>

#include "fleet/snapshot_pacer.hpp"

namespace armd::fleet {
namespace {

using namespace std::chrono_literals;

Snapshot with_cells(std::size_t count) {
    Snapshot snapshot{{"mqtt://broker:1883", true, std::nullopt}, {}};
    for (std::size_t i = 0; i < count; ++i) snapshot.cells.push_back(CellRow{.cell = "cell-" + std::to_string(i)});
    return snapshot;
}

class FleetPacer : public ::testing::Test {
protected:
    SnapshotPacer make(std::chrono::milliseconds interval) {
        return SnapshotPacer(
            io.get_executor(), interval, [this](auto) { return with_cells(cells); },
            [this](const Snapshot& s) { handed.push_back(s); });
    }
    // Runs the io_context until `count` snapshots were handed over, or 10 s passed.
    bool run_until(std::size_t count) {
        const auto deadline = std::chrono::steady_clock::now() + 10s;
        while (handed.size() < count && std::chrono::steady_clock::now() < deadline) io.run_one_for(100ms);
        return handed.size() >= count;
    }

    boost::asio::io_context io;
    std::size_t cells = 1;
    std::vector<Snapshot> handed;
};

TEST_F(FleetPacer, HandsOnAChangeAtOnceAndTheSameViewNeverAgain) {
    auto pacer = make(1h);
    pacer.poke();
    ASSERT_EQ(handed.size(), 1u);
    pacer.poke();
    EXPECT_EQ(handed.size(), 1u) << "nothing changed";
    cells = 2;
    pacer.poke();
    EXPECT_EQ(handed.size(), 1u) << "within the interval a change waits";
}

TEST_F(FleetPacer, AChangeHeldBackGoesOutOnceTheIntervalHasPassed) {
    auto pacer = make(20ms);
    pacer.poke();
    cells = 2;
    pacer.poke();
    ASSERT_TRUE(run_until(2));
    EXPECT_EQ(handed.back().cells.size(), 2u);
}

TEST_F(FleetPacer, LooksAgainWithoutBeingPoked) {
    auto pacer = make(20ms);
    pacer.poke();
    cells = 3;  // as when objects leave the rate's window: no message says so
    ASSERT_TRUE(run_until(2));
    EXPECT_EQ(handed.back().cells.size(), 3u);
}

}  // namespace
}  // namespace armd::fleet
