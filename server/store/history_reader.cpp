#include "store/history_reader.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <utility>

namespace armd::store {

namespace {

// query_only: a reader can never write, whatever SQL reaches it. The busy timeout covers a
// checkpoint's brief lock. 16 MiB of page cache per worker keeps a page's index walk and the
// cells' seeks in memory without reaching the writer's 64 MiB.
constexpr std::string_view reader_settings =
    "PRAGMA query_only = ON;"
    "PRAGMA busy_timeout = 5000;";
constexpr std::string_view worker_cache = "PRAGMA cache_size = -16384;";

Error busy(std::string what) { return make_error("busy", std::move(what)); }

}  // namespace

struct HistoryReader::Slots {
    std::mutex mutex;
    std::size_t open = 0;
};

Result<Database> open_reader(const std::string& path) {
    auto db = Database::open(path);
    if (!db) return db.error();
    if (auto status = db->exec(reader_settings); !status) return status.error();
    return db;
}

HistoryReader::HistoryReader(std::string path, HistoryReaderLimits limits)
    : path_(std::move(path)), limits_(limits), export_slots_(std::make_shared<Slots>()) {}

Result<std::unique_ptr<HistoryReader>> HistoryReader::open(const std::string& path, HistoryReaderLimits limits) {
    std::vector<Database> connections;
    for (std::size_t i = 0; i < limits.workers; ++i) {
        auto db = open_reader(path);
        if (!db) return db.error();
        if (auto status = db->exec(worker_cache); !status) return status.error();
        // Reading the schema now turns a file that is no database into an error at start.
        if (auto status = db->exec("SELECT count(*) FROM sqlite_schema"); !status) return status.error();
        connections.push_back(std::move(db).value());
    }
    std::unique_ptr<HistoryReader> reader(new HistoryReader(path, limits));
    for (auto& db : connections) {
        reader->threads_.emplace_back([r = reader.get(), db = std::move(db)]() mutable { r->run(std::move(db)); });
    }
    return reader;
}

HistoryReader::~HistoryReader() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (auto& thread : threads_) thread.join();
}

Status HistoryReader::submit(Work work) {
    {
        std::lock_guard lock(mutex_);
        if (admitted_waiting_ >= limits_.waiting) {
            return busy("the history is answering " + std::to_string(limits_.workers + limits_.waiting) +
                        " queries already; try again shortly");
        }
        queue_.push_back({std::move(work), true});
        ++admitted_waiting_;
    }
    wake_.notify_one();
    return Ok{};
}

void HistoryReader::resume(Work work) {
    {
        std::lock_guard lock(mutex_);
        queue_.push_back({std::move(work), false});
    }
    wake_.notify_one();
}

Result<std::unique_ptr<AdmittedExport>> HistoryReader::open_export(const ObjectFilter& filter,
                                                                    const Ordering& ordering) {
    {
        std::lock_guard lock(export_slots_->mutex);
        if (export_slots_->open >= limits_.exports) {
            return busy(std::to_string(limits_.exports) + " exports are running already; try again when one ends");
        }
        ++export_slots_->open;
    }
    std::shared_ptr<void> slot(nullptr, [slots = export_slots_](void*) {
        std::lock_guard lock(slots->mutex);
        --slots->open;
    });
    auto own = open_reader(path_);
    if (!own) return own.error();
    auto csv = CsvExport::open(*own, filter, ordering, std::move(own).value());
    if (!csv) return csv.error();
    return std::unique_ptr<AdmittedExport>(new AdmittedExport(std::move(slot), std::move(csv).value()));
}

// A worker yields the CPU to the io_context: on two cores, with both workers scanning, the
// control requests' tail doubled when the scheduler treated them alike.
constexpr int worker_niceness = 10;

// Runs until stopped and the queue is empty, so no caller is left waiting for an answer.
void HistoryReader::run(Database db) {
    // Best effort: a thread may always lower its own priority, and if it could not, it would
    // only compete as before.
    (void)setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), worker_niceness);
    for (;;) {
        Work work;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
            if (queue_.empty()) return;
            Queued next = std::move(queue_.front());
            queue_.pop_front();
            if (next.admitted) --admitted_waiting_;
            work = std::move(next.work);
        }
        work(db);
    }
}

}  // namespace armd::store
