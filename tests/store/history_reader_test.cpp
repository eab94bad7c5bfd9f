// The history reader: work runs on its workers, never on the caller; a long query does not hold
// up another; at most `workers` run and `waiting` wait, the rest are refused "busy"; exports
// are bounded and stream on the workers; a failing database comes back as an error value. Every
// wait is on an event (a future), with a deadline that only a broken reader reaches.
#include "store/history_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <future>
#include <thread>

#include "store_fixture.hpp"

namespace armd::store::testing {
namespace {

constexpr auto kDeadline = std::chrono::seconds(10);

template <typename T>
bool arrives(std::future<T>& future) {
    return future.wait_for(kDeadline) == std::future_status::ready;
}

// A work that parks on its worker until released, telling when it has started. Released when it
// goes, so a failed assertion never leaves a worker parked for the reader's destructor to join.
class Parked {
public:
    Parked() = default;
    Parked(const Parked&) = delete;
    Parked& operator=(const Parked&) = delete;
    ~Parked() { release(); }

    HistoryReader::Work work() {
        return [entered = entered_, gate = gate_future_](Database&) {
            entered->set_value();
            gate.wait();
        };
    }
    bool entered() {
        auto entered = entered_->get_future();
        return arrives(entered);
    }
    void release() {
        if (released_) return;
        released_ = true;
        gate_.set_value();
    }

private:
    std::shared_ptr<std::promise<void>> entered_ = std::make_shared<std::promise<void>>();
    std::promise<void> gate_;
    std::shared_future<void> gate_future_ = gate_.get_future().share();
    bool released_ = false;
};

class HistoryReaderTest : public StoreTest {
protected:
    void SetUp() override {
        store_.emplace(open_store());
        const Job job = start_job(*store_);
        std::vector<SortedObject> objects;
        for (int i = 0; i < 500; ++i) objects.push_back(object_of(job, i * 7.0, 20 + i % 60));
        ASSERT_TRUE(store_->record_objects(objects).ok());
    }

    std::unique_ptr<HistoryReader> open_reader_with(HistoryReaderLimits limits) {
        auto reader = HistoryReader::open(path_, limits);
        if (!reader) ADD_FAILURE() << reader.error().code << ": " << reader.error().message;
        return std::move(reader).value();
    }

    std::optional<Store> store_;
};

TEST_F(HistoryReaderTest, RunsWorkOnAWorkerWithItsOwnConnection) {
    auto reader = open_reader_with({});
    std::promise<std::pair<std::thread::id, std::int64_t>> answer;
    auto answered = answer.get_future();
    ASSERT_TRUE(reader->submit([&answer](Database& db) {
                          ObjectQuery total_only;
                          total_only.limit = 0;
                          auto page = query_objects(db, total_only);
                          answer.set_value({std::this_thread::get_id(), page ? page->total : -1});
                      }).ok());
    ASSERT_TRUE(arrives(answered));
    const auto [thread, total] = answered.get();
    EXPECT_NE(thread, std::this_thread::get_id());
    EXPECT_EQ(total, 500);
}

TEST_F(HistoryReaderTest, ALongQueryDoesNotHoldUpAnother) {
    auto reader = open_reader_with({.workers = 2});
    Parked export_in_progress;
    ASSERT_TRUE(reader->submit(export_in_progress.work()).ok());
    ASSERT_TRUE(export_in_progress.entered());
    std::promise<void> stats;
    auto stats_done = stats.get_future();
    ASSERT_TRUE(reader->submit([&stats](Database& db) {
                          ASSERT_TRUE(statistics(db, {}, 0.005).ok());
                          stats.set_value();
                      }).ok());
    // Answered while the first is still parked: the second worker took it.
    EXPECT_TRUE(arrives(stats_done));
    export_in_progress.release();
}

TEST_F(HistoryReaderTest, AtMostWorkersRunAndWaitingWaitTheRestAreBusy) {
    // Before the reader: its destructor joins the workers, which may still be counting down.
    std::atomic<int> running = 0;
    std::atomic<int> most = 0;
    auto reader = open_reader_with({.workers = 2, .waiting = 1});
    Parked first;
    Parked second;
    auto counted = [&](Parked& parked) {
        return [&, inner = parked.work()](Database& db) {
            most = std::max(most.load(), ++running);
            inner(db);
            --running;
        };
    };
    // Each taken by a worker before the next: a work still queued counts as waiting.
    ASSERT_TRUE(reader->submit(counted(first)).ok());
    ASSERT_TRUE(first.entered());
    ASSERT_TRUE(reader->submit(counted(second)).ok());
    ASSERT_TRUE(second.entered());
    std::promise<void> third;
    auto third_ran = third.get_future();
    ASSERT_TRUE(reader->submit([&](Database&) {
                          most = std::max(most.load(), ++running);
                          --running;
                          third.set_value();
                      }).ok());
    const Status fourth = reader->submit([](Database&) { ADD_FAILURE() << "a refused work ran"; });
    ASSERT_FALSE(fourth.ok());
    EXPECT_EQ(fourth.error().code, "busy");
    // An export's next chunk is not a newcomer: it is queued past the bound.
    std::promise<void> resumed;
    auto resumed_ran = resumed.get_future();
    reader->resume([&resumed](Database&) { resumed.set_value(); });
    first.release();
    second.release();
    EXPECT_TRUE(arrives(third_ran));
    EXPECT_TRUE(arrives(resumed_ran));
    EXPECT_EQ(most.load(), 2);
    // With the queue drained, newcomers are admitted again.
    std::promise<void> later;
    auto later_ran = later.get_future();
    ASSERT_TRUE(reader->submit([&later](Database&) { later.set_value(); }).ok());
    EXPECT_TRUE(arrives(later_ran));
}

TEST_F(HistoryReaderTest, ExportsAreBoundedAndStreamOnTheWorkers) {
    auto reader = open_reader_with({.exports = 1});
    std::promise<Result<std::unique_ptr<AdmittedExport>>> opened;
    auto first = opened.get_future();
    ASSERT_TRUE(reader->submit([&](Database&) { opened.set_value(reader->open_export({}, Ordering{})); }).ok());
    ASSERT_TRUE(arrives(first));
    auto rows = first.get();
    ASSERT_TRUE(rows.ok()) << rows.error().message;
    auto second = reader->open_export({}, Ordering{});
    ASSERT_FALSE(second.ok());
    EXPECT_EQ(second.error().code, "busy");

    // A writer going on meanwhile does not reach the export's snapshot.
    std::size_t lines = 0;
    bool wrote = false;
    for (;;) {
        std::promise<Result<std::string>> chunk;
        auto next = chunk.get_future();
        reader->resume([&](Database&) { chunk.set_value((*rows)->next(1024)); });
        ASSERT_TRUE(arrives(next));
        auto piece = next.get();
        ASSERT_TRUE(piece.ok()) << piece.error().message;
        if (piece->empty()) break;
        lines += static_cast<std::size_t>(std::count(piece->begin(), piece->end(), '\n'));
        if (!wrote) {
            const Job job = start_job(*store_, 1);
            ASSERT_TRUE(store_->record_object(object_of(job, 1e6, 50)).ok());
            wrote = true;
        }
    }
    EXPECT_EQ(lines, 501u);
    rows->reset();
    EXPECT_TRUE(reader->open_export({}, Ordering{}).ok());
}

TEST_F(HistoryReaderTest, ABadFilterIsRefusedBeforeAnExportTakesASlot) {
    auto reader = open_reader_with({.exports = 1});
    ObjectFilter bad;
    bad.height_min_m = 0.05;
    bad.height_max_m = 0.01;
    auto refused = reader->open_export(bad, Ordering{});
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().code, "invalid_filter");
    EXPECT_TRUE(reader->open_export({}, Ordering{}).ok());
}

TEST_F(HistoryReaderTest, AFileThatIsNoDatabaseIsRefusedAtOpen) {
    const auto path = dir_ / "not-a-database.db";
    std::ofstream(path) << std::string(8192, 'x');
    auto reader = HistoryReader::open(path.string());
    ASSERT_FALSE(reader.ok());
    EXPECT_EQ(reader.error().code, "db_error");
}

TEST_F(HistoryReaderTest, ACorruptDatabaseComesBackAsAnError) {
    store_.reset();  // checkpointed and closed: every page is in the main file
    auto reader = open_reader_with({.workers = 1});
    {
        // Page 1 (the schema) stays; every later page becomes noise.
        std::fstream file(path_, std::ios::in | std::ios::out | std::ios::binary);
        file.seekp(4096);
        const std::string noise(1 << 20, '\xa5');
        file.write(noise.data(), static_cast<std::streamsize>(noise.size()));
    }
    std::promise<Result<Statistics>> answer;
    auto answered = answer.get_future();
    ASSERT_TRUE(reader->submit([&answer](Database& db) { answer.set_value(statistics_from_rows(db, {}, 0.005)); }).ok());
    ASSERT_TRUE(arrives(answered));
    auto stats = answered.get();
    ASSERT_FALSE(stats.ok());
    EXPECT_EQ(stats.error().code, "db_error");
    EXPECT_FALSE(stats.error().message.empty());
}

}  // namespace
}  // namespace armd::store::testing
