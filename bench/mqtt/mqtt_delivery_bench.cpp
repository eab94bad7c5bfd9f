// Issue 18's delivery figures, through armd's own broker link and outbox publisher, to a real
// mosquitto on loopback:
//   latency  one cell, objects committed at a steady rate: commit -> a subscriber has it, p50/p99
//            (goal p99 < 20 ms)
//   outage   the broker stopped for --outage-s while a cell records at full speed, then started:
//            how long until the outbox is empty (goal within 5 s of the broker's return)
//   fleet    --cells cells at one object per second each for --minutes: the deepest outbox seen
//            (goal: no backlog), the latency, and the CPU time and memory the publishing costs
// --quick shortens every phase for a smoke run.
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bench_must.hpp"
#include "broker.hpp"
#include "mqtt/mqtt_link.hpp"
#include "mqtt/outbox_publisher.hpp"
#include "store/store.hpp"

namespace {

namespace net = boost::asio;
namespace fs = std::filesystem;
using namespace armd;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct Options {
    int latency_objects = 2000;
    std::chrono::seconds outage{60};
    int cells = 10;
    double minutes = 10;
};

mqtt::MqttConfig link_config(const mqtt::test::Broker& broker, const std::string& user, const std::string& id) {
    mqtt::MqttConfig c;
    c.url = broker.url();
    c.broker = bench::must(mqtt::parse_broker_url(c.url), "url");
    c.username = user;
    c.password = mqtt::test::Broker::password(user);
    c.client_id = id;
    c.cell = id;
    c.topic_prefix = "bench";
    return c;
}

// One cell's store, outbox publisher and broker link, on the bench's io_context.
class Cell {
public:
    Cell(net::io_context& io, const mqtt::test::Broker& broker, const fs::path& dir, std::string name)
        : io_(io), name_(std::move(name)), store_(bench::must(store::Store::open((dir / (name_ + ".db")).string()), "store")) {
        (void)store::set_outbox_enabled(store_.database(), true);
        job_ = bench::must(store_.create_job(2, "{}", store::timestamp_now()), "job");
        const auto config = link_config(broker, "cell", name_);
        outbox_ = std::make_unique<mqtt::OutboxPublisher>(io.get_executor(), store_.database(), store::OutboxBounds{}, name_,
                                                          [this](const std::string& payload) {
                                                              return link_->publish("bench/" + name_ + "/objects", payload, 1, false);
                                                          });
        link_ = bench::must(mqtt::MqttLink::start(io.get_executor(), config, {"bench/" + name_ + "/online", "offline"},
                                                  {.connected = [this] { outbox_->connected(); },
                                                   .disconnected = [this](std::string) { outbox_->disconnected(); },
                                                   .acknowledged = [this](int mid) { outbox_->acknowledged(mid); },
                                                   .message = {}}),
                            "link");
    }
    ~Cell() { link_.reset(); }

    // On the io_context: one object row (and its outbox entry), then the publisher told.
    std::int64_t record(int n) {
        store::SortedObject o;
        o.job_id = job_.id;
        o.time = store::timestamp_now();
        o.mode = 2;
        o.raw_samples = {300, 301, 299};
        o.distance_m = 0.1;
        o.height_m = 0.02 + 0.001 * (n % 50);
        o.height_class = n % 2 ? store::HeightClass::tall_object : store::HeightClass::short_object;
        o.confidence = 0.9;
        o.destination = "bucket_left";
        const auto id = bench::must(store_.record_object(o), "record");
        committed_[id] = Clock::now();
        outbox_->wake();
        return id;
    }
    std::int64_t depth() const { return outbox_->figures().depth; }
    const std::string& name() const { return name_; }
    Clock::time_point committed(std::int64_t id) const { return committed_.at(id); }

private:
    net::io_context& io_;
    std::string name_;
    store::Store store_;
    store::Job job_;
    std::map<std::int64_t, Clock::time_point> committed_;
    std::unique_ptr<mqtt::OutboxPublisher> outbox_;
    std::unique_ptr<mqtt::MqttLink> link_;
};

// A plant's subscriber on bench/+/objects: the first arrival of each (cell, id).
class Plant {
public:
    Plant(net::io_context& io, const mqtt::test::Broker& broker) {
        link_ = bench::must(mqtt::MqttLink::start(io.get_executor(), link_config(broker, "consumer", "plant"), {"bench/plant/online", "offline"},
                                                  {.connected = [this] { (void)link_->subscribe("bench/+/objects", 1); subscribed_ = true; },
                                                   .disconnected = [this](std::string) { subscribed_ = false; },
                                                   .acknowledged = {},
                                                   .message = [this](std::string, std::string payload) { on_message(payload); }}),
                            "plant link");
    }
    bool subscribed() const { return subscribed_; }
    std::size_t count() const { return arrived_.size(); }
    std::optional<Clock::time_point> arrival(const std::string& cell, std::int64_t id) const {
        const auto it = arrived_.find({cell, id});
        return it == arrived_.end() ? std::nullopt : std::optional(it->second);
    }

private:
    void on_message(const std::string& payload) {
        const auto now = Clock::now();
        const auto message = nlohmann::json::parse(payload);
        arrived_.try_emplace({message["cell"].get<std::string>(), message["object"]["id"].get<std::int64_t>()}, now);
    }
    std::map<std::pair<std::string, std::int64_t>, Clock::time_point> arrived_;
    bool subscribed_ = false;
    std::unique_ptr<mqtt::MqttLink> link_;
};

// Runs `f` on the io_context and waits for its result.
template <typename F>
auto on_io(net::io_context& io, F f) {
    std::packaged_task<decltype(f())()> task(std::move(f));
    auto result = task.get_future();
    net::post(io, [&task] { task(); });
    return result.get();
}

template <typename F>
bool wait_until(net::io_context& io, F done, std::chrono::seconds deadline) {
    const auto end = Clock::now() + deadline;
    while (!on_io(io, done)) {
        if (Clock::now() > end) return false;
        std::this_thread::sleep_for(1ms);  // a bench's poll: there is no event for "all delivered"
    }
    return true;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

double cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
}

double rss_mib() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// Records `per_cell` objects on every cell, one every `period`, and returns the latencies (ms).
std::vector<double> produce(net::io_context& io, std::vector<std::unique_ptr<Cell>>& cells, const Plant& plant, int per_cell,
                            std::chrono::microseconds period, std::int64_t& deepest) {
    std::vector<std::pair<Cell*, std::int64_t>> sent;
    auto next = Clock::now();
    for (int n = 0; n < per_cell; ++n) {
        next += period;
        std::this_thread::sleep_until(next);
        on_io(io, [&] {
            for (auto& cell : cells) {
                sent.emplace_back(cell.get(), cell->record(n));
                deepest = std::max(deepest, cell->depth());
            }
            return 0;
        });
    }
    wait_until(io, [&] {
        return std::all_of(sent.begin(), sent.end(), [&](const auto& s) { return plant.arrival(s.first->name(), s.second).has_value(); });
    }, 60s);
    return on_io(io, [&] {
        std::vector<double> ms;
        for (const auto& [cell, id] : sent) {
            if (const auto at = plant.arrival(cell->name(), id)) ms.push_back(std::chrono::duration<double, std::milli>(*at - cell->committed(id)).count());
        }
        return ms;
    });
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        const auto value = [&] { return i + 1 < argc ? std::stod(argv[++i]) : 0.0; };
        if (flag == "--quick") o = {.latency_objects = 300, .outage = 5s, .cells = 10, .minutes = 0.5};
        else if (flag == "--latency-objects") o.latency_objects = static_cast<int>(value());
        else if (flag == "--outage-s") o.outage = std::chrono::seconds(static_cast<int>(value()));
        else if (flag == "--cells") o.cells = static_cast<int>(value());
        else if (flag == "--minutes") o.minutes = value();
        else {
            std::fprintf(stderr, "usage: bench_mqtt_delivery [--quick] [--latency-objects N] [--outage-s S] [--cells N] [--minutes M]\n");
            std::exit(2);
        }
    }
    return o;
}

}  // namespace

int main(int argc, char** argv) {
    const Options options = parse(argc, argv);
    mqtt::test::Broker broker("bench");
    const fs::path dir = broker.dir() / "cells";
    fs::create_directories(dir);
    net::io_context io;
    auto work = net::make_work_guard(io);
    std::thread io_thread([&] { io.run(); });
    auto plant = std::make_unique<Plant>(io, broker);
    wait_until(io, [&] { return plant->subscribed(); }, 10s);

    {   // latency: one cell, 50 objects per second
        std::vector<std::unique_ptr<Cell>> one;
        one.push_back(on_io(io, [&] { return std::make_unique<Cell>(io, broker, dir, "latency"); }));
        std::this_thread::sleep_for(500ms);  // the cell's connection and the plant's subscription settle
        std::int64_t deepest = 0;
        const auto ms = produce(io, one, *plant, options.latency_objects, 20ms, deepest);
        std::printf("latency: %zu objects, commit -> subscriber p50 %.2f ms, p99 %.2f ms, max %.2f ms (goal p99 < 20 ms)\n",
                    ms.size(), percentile(ms, 0.5), percentile(ms, 0.99), percentile(ms, 1.0));
        on_io(io, [&] { one.clear(); return 0; });
    }

    {   // outage: full speed (10 objects a second, past any real cell) while the broker is stopped
        auto cell = on_io(io, [&] { return std::make_unique<Cell>(io, broker, dir, "outage"); });
        std::this_thread::sleep_for(500ms);
        broker.stop();
        const auto end = Clock::now() + options.outage;
        int recorded = 0;
        for (auto next = Clock::now(); next < end; next += 100ms, ++recorded) {
            std::this_thread::sleep_until(next);
            on_io(io, [&] { return cell->record(recorded); });
        }
        const auto depth = on_io(io, [&] { return cell->depth(); });
        broker.start();
        const auto back = Clock::now();
        const bool drained = wait_until(io, [&] { return cell->depth() == 0; }, 60s);
        std::printf("outage: %lld s, %lld objects held; %s %.2f s after the broker listened again (goal < 5 s)\n",
                    static_cast<long long>(options.outage.count()), static_cast<long long>(depth),
                    drained ? "drained" : "NOT drained", std::chrono::duration<double>(Clock::now() - back).count());
        on_io(io, [&] { cell.reset(); return 0; });
        wait_until(io, [&] { return plant->subscribed(); }, 10s);
    }

    {   // fleet: N cells, one object per second each
        const double rss_before = rss_mib();
        std::vector<std::unique_ptr<Cell>> cells;
        for (int i = 0; i < options.cells; ++i)
            cells.push_back(on_io(io, [&] { return std::make_unique<Cell>(io, broker, dir, "cell" + std::to_string(i)); }));
        std::this_thread::sleep_for(1s);
        const double rss_cells = rss_mib();
        const double cpu_before = cpu_seconds();
        std::int64_t deepest = 0;
        const int per_cell = static_cast<int>(options.minutes * 60);
        const auto ms = produce(io, cells, *plant, per_cell, 1s, deepest);
        const double cpu = cpu_seconds() - cpu_before;
        const double objects = static_cast<double>(per_cell) * options.cells;
        std::printf("fleet: %d cells x %d objects (1/s each, %.1f min): delivered %zu, deepest outbox %lld (goal: no backlog), "
                    "p50 %.2f ms, p99 %.2f ms\n",
                    options.cells, per_cell, options.minutes, ms.size(), static_cast<long long>(deepest),
                    percentile(ms, 0.5), percentile(ms, 0.99));
        std::printf("cost: %.3f ms of CPU per object (publisher, broker link and the plant's subscriber together; %.1f%% of one core "
                    "at %d objects/s), %.2f MiB resident per cell\n",
                    cpu * 1000 / objects, 100 * cpu / (options.minutes * 60), options.cells,
                    (rss_cells - rss_before) / options.cells);
        on_io(io, [&] { cells.clear(); return 0; });
    }
    on_io(io, [&] { plant.reset(); return 0; });
    work.reset();
    io_thread.join();
    return 0;
}
