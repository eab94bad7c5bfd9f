// The history store on a million objects in a real file: a filtered page with its total, a
// row's insert during sorting, statistics and a CSV export. Prints figures; asserts nothing.
//   bench_store [db-path]   (default: a file in the temp directory, removed afterwards; a
//                            given file that already holds the objects is reused as it is)
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "store/store.hpp"

namespace {

using namespace armd::store;
using Clock = std::chrono::steady_clock;

constexpr int job_count = 1000;
constexpr int objects_per_job = 1000;
constexpr double cycle_s = 7.0;  // about the paper's arm, one servo at a time

Timestamp at_seconds(double seconds) {
    return Timestamp(std::chrono::microseconds(static_cast<std::int64_t>(seconds * 1e6)));
}

double elapsed_ms(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void die(const armd::Error& error) {
    std::fprintf(stderr, "bench_store: %s: %s\n", error.code.c_str(), error.message.c_str());
    std::exit(1);
}

template <typename T>
T checked(armd::Result<T> result) {
    if (!result) die(result.error());
    return std::move(result).value();
}

SortedObject make_object(const Job& job, double time_s, std::mt19937& random) {
    std::normal_distribution<double> short_mm(22, 6);
    std::normal_distribution<double> tall_mm(70, 15);
    std::uniform_int_distribution<int> percent(0, 99);
    const bool tall = percent(random) < 50;
    const int fate = percent(random);
    SortedObject object;
    object.job_id = job.id;
    object.time = at_seconds(time_s);
    object.mode = job.mode;
    object.raw_samples = {301, 305, 299, 302, 300, 298, 303};
    object.height_m = (tall ? tall_mm(random) : short_mm(random)) / 1000;
    object.distance_m = 0.138 - object.height_m;
    object.height_class = fate == 0 ? HeightClass::unknown
                          : tall    ? HeightClass::tall_object
                                    : HeightClass::short_object;
    object.outcome = fate == 0 ? Outcome::flagged : fate < 3 ? Outcome::dropped : Outcome::placed;
    object.confidence = 0.9;
    object.destination = tall ? "bucket_right" : "bucket_left";
    object.cycle_time_s = cycle_s;
    return object;
}

// Jobs stay running while their objects go in (record_objects refuses ended jobs), then all
// but the last end.
void fill(Store& store) {
    std::mt19937 random(42);
    std::vector<SortedObject> objects;
    objects.reserve(static_cast<std::size_t>(job_count) * objects_per_job);
    std::vector<std::pair<std::int64_t, double>> ends;
    double time_s = 0;
    for (int j = 0; j < job_count; ++j) {
        const Job job =
            checked(store.create_job(1 + j % 3, R"({"count": 1000})", at_seconds(time_s)));
        for (int i = 0; i < objects_per_job; ++i) {
            objects.push_back(make_object(job, time_s, random));
            time_s += cycle_s;
        }
        ends.emplace_back(job.id, time_s);
    }
    const auto start = Clock::now();
    if (auto status = store.record_objects(objects); !status) die(status.error());
    std::printf("setup: %zu objects in one transaction: %.1f s (%.1f us per object)\n",
                objects.size(), elapsed_ms(start) / 1000,
                elapsed_ms(start) * 1000 / static_cast<double>(objects.size()));
    ends.pop_back();
    for (const auto& [id, end_s] : ends) {
        (void)checked(store.finish_job(id, JobStatus::completed, "", at_seconds(end_s)));
    }
}

// CPU time of this thread: the machine the bench runs on may be shared, and wall time then
// measures the neighbours as much as the store.
double cpu_ms() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) / 1e6;
}

struct Figures {
    double median_ms;
    double worst_ms;
    double median_cpu_ms;
};

Figures measure(int repetitions, const std::function<void(int)>& run) {
    std::vector<double> times;
    std::vector<double> cpu_times;
    for (int i = 0; i < repetitions; ++i) {
        const auto start = Clock::now();
        const double cpu_start = cpu_ms();
        run(i);
        cpu_times.push_back(cpu_ms() - cpu_start);
        times.push_back(elapsed_ms(start));
    }
    std::sort(times.begin(), times.end());
    std::sort(cpu_times.begin(), cpu_times.end());
    return {times[times.size() / 2], times.back(), cpu_times[cpu_times.size() / 2]};
}

void report_query(Store& store, const char* name, const std::function<ObjectQuery(int)>& make) {
    std::int64_t total = 0;
    const Figures page = measure(50, [&](int i) { total = checked(store.query_objects(make(i))).total; });
    const Figures count = measure(50, [&](int i) {
        ObjectQuery query = make(i);
        query.limit = 0;
        (void)checked(store.query_objects(query));
    });
    std::printf("%-40s %7.3f ms (cpu %6.3f, worst %7.3f)  total alone %6.3f ms (cpu %6.3f)"
                "  total=%lld\n",
                name, page.median_ms, page.median_cpu_ms, page.worst_ms, count.median_ms,
                count.median_cpu_ms, static_cast<long long>(total));
}

void report_queries(Store& store) {
    const double span_s = job_count * objects_per_job * cycle_s;
    const double week_s = 7 * 24 * 3600.0;
    std::printf("\nfiltered pages, limit 50 with the total (median of 50 runs, windows vary):\n");
    report_query(store, "tall + 50..100 mm + one week", [&](int i) {
        ObjectQuery q;
        q.filter.height_class = HeightClass::tall_object;
        q.filter.height_min_m = 0.050;
        q.filter.height_max_m = 0.1005;
        q.filter.from = at_seconds(i * (span_s - week_s) / 50);
        q.filter.to = at_seconds(i * (span_s - week_s) / 50 + week_s);
        return q;
    });
    report_query(store, "tall + 50..100 mm + whole span (worst)", [&](int i) {
        ObjectQuery q;
        q.filter.height_class = HeightClass::tall_object;
        q.filter.height_min_m = 0.0503 + i * 1e-5;
        q.filter.height_max_m = 0.1003;
        q.filter.from = at_seconds(0);
        q.filter.to = at_seconds(span_s);
        return q;
    });
    report_query(store, "no filter", [](int) { return ObjectQuery{}; });
    report_query(store, "height 30.5..120.5 mm only", [](int) {
        ObjectQuery q;
        q.filter.height_min_m = 0.0305;
        q.filter.height_max_m = 0.1205;
        return q;
    });
    report_query(store, "short + dropped + mode 2, by height", [](int) {
        ObjectQuery q;
        q.filter.height_class = HeightClass::short_object;
        q.filter.outcome = Outcome::dropped;
        q.filter.mode = 2;
        q.order = {OrderField::height, Direction::ascending};
        return q;
    });
    report_query(store, "one job", [](int i) {
        ObjectQuery q;
        q.filter.job_id = 1 + i * 19;
        return q;
    });
    report_query(store, "tall, page at offset 5000", [](int) {
        ObjectQuery q;
        q.filter.height_class = HeightClass::tall_object;
        q.offset = 5000;
        return q;
    });
}

void report_inserts(Store& store) {
    const Job job = checked(store.create_job(2, "{}", at_seconds(1e9)));
    std::mt19937 random(7);
    double time_s = 1e9;
    const Figures insert = measure(1000, [&](int) {
        (void)checked(store.record_object(make_object(job, time_s += cycle_s, random)));
    });
    std::printf("\nrecord_object (own transaction, WAL): median %.3f ms (cpu %.3f), "
                "worst of 1000 %.3f ms\n",
                insert.median_ms, insert.median_cpu_ms, insert.worst_ms);
}

void report_statistics_and_csv(Store& store) {
    ObjectFilter week;
    week.from = at_seconds(0);
    week.to = at_seconds(7 * 24 * 3600.0);
    const Figures stats_week = measure(5, [&](int) { (void)checked(store.statistics(week, 0.005)); });
    const Figures stats_all = measure(3, [&](int) { (void)checked(store.statistics({}, 0.005)); });
    std::printf("statistics, one week: %.1f ms (cpu %.1f); all rows: %.1f ms (cpu %.1f)\n",
                stats_week.median_ms, stats_week.median_cpu_ms, stats_all.median_ms,
                stats_all.median_cpu_ms);
    std::size_t bytes = 0;
    const auto start = Clock::now();
    CsvExport rows = checked(store.csv_export({}, {}));
    for (std::string chunk = checked(rows.next()); !chunk.empty(); chunk = checked(rows.next())) bytes += chunk.size();
    std::printf("CSV export, all rows: %.1f s, %.1f MB\n", elapsed_ms(start) / 1000, bytes / 1e6);
}

}  // namespace

int main(int argc, char** argv) {
    const bool temporary = argc < 2;
    const std::string path = temporary
        ? (std::filesystem::temp_directory_path() / "armd_bench_store.db").string()
        : argv[1];
    if (temporary) {
        for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    }
    Store store = checked(Store::open(path));
    ObjectQuery count_only;
    count_only.limit = 0;
    if (checked(store.query_objects(count_only)).total < job_count * objects_per_job) {
        fill(store);
    }
    std::printf("file: %.0f MB\n", static_cast<double>(std::filesystem::file_size(path)) / 1e6);
    report_queries(store);
    report_inserts(store);
    report_statistics_and_csv(store);
    if (temporary) {
        for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    }
}
