#pragma once
// History reads (pages, statistics, CSV exports) on worker threads of their own, each with its
// own read-only connection to the store's file. The io_context that would otherwise run them
// also runs the e-stop, the jog dead-man and the device link, and a statistics or an export over
// a million rows held all of those for seconds. WAL lets these readers run beside the one
// writer, which stays with the Store on the io_context.
//
// Bounded both ways: `workers` queries run at once, at most `waiting` more wait for a worker, and
// at most `exports` CSV exports are open (each holds a connection and a read snapshot). Past a
// bound the caller is told "busy" at once rather than queued without end. The reader knows no
// event loop: work is a function run on a worker, and hands its result back however its caller
// needs (the routes post it to the io_context).
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/result.hpp"
#include "store/csv_export.hpp"
#include "store/database.hpp"
#include "store/filter.hpp"

namespace armd::store {

struct HistoryReaderLimits {
    std::size_t workers = 2;
    std::size_t waiting = 8;
    std::size_t exports = 2;
};

// A read-only connection to `path` (query_only, with the busy timeout), for readers beside the
// writer.
Result<Database> open_reader(const std::string& path);

class HistoryReader;

// An open CSV export admitted by the reader; it counts against HistoryReaderLimits::exports
// until it is destroyed. next() steps the export's own connection, so call it on a worker
// (HistoryReader::resume), one call at a time.
class AdmittedExport {
public:
    AdmittedExport(const AdmittedExport&) = delete;
    AdmittedExport& operator=(const AdmittedExport&) = delete;

    Result<std::string> next(std::size_t chunk_bytes = default_csv_chunk_bytes) { return export_.next(chunk_bytes); }

private:
    friend class HistoryReader;
    AdmittedExport(std::shared_ptr<void> slot, CsvExport csv) : slot_(std::move(slot)), export_(std::move(csv)) {}
    std::shared_ptr<void> slot_;  // gives the slot back when the export goes
    CsvExport export_;
};

class HistoryReader {
public:
    // Opens one connection per worker and starts them: a file that cannot be read is refused
    // here ("db_error"), not at the first request.
    static Result<std::unique_ptr<HistoryReader>> open(const std::string& path, HistoryReaderLimits limits = {});
    HistoryReader(const HistoryReader&) = delete;
    HistoryReader& operator=(const HistoryReader&) = delete;
    // Runs what is still waiting, then joins the workers: every caller gets its answer.
    ~HistoryReader();

    using Work = std::function<void(Database&)>;

    // Queues `work` for the next free worker, which runs it with its own connection. Error
    // "busy" when `waiting` works are already waiting.
    Status submit(Work work);
    // The next step of work already admitted (an export's next chunk): queued past the
    // `waiting` bound, so an export under way is never cut short by newcomers. At most one
    // step per open export waits at a time, so the queue stays bounded.
    void resume(Work work);

    // On the calling worker: opens an export on a connection of its own, whose snapshot lasts
    // as long as the export. "busy" when `exports` are open; "invalid_filter" for a bad filter.
    Result<std::unique_ptr<AdmittedExport>> open_export(const ObjectFilter& filter, const Ordering& ordering);

    const HistoryReaderLimits& limits() const { return limits_; }

private:
    struct Slots;
    struct Queued {
        Work work;
        bool admitted;  // by submit(), and so counted against `waiting`
    };
    HistoryReader(std::string path, HistoryReaderLimits limits);
    void run(Database db);

    std::string path_;
    HistoryReaderLimits limits_;
    std::shared_ptr<Slots> export_slots_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Queued> queue_;
    std::size_t admitted_waiting_ = 0;
    bool stopping_ = false;
    std::vector<std::thread> threads_;
};

}  // namespace armd::store
