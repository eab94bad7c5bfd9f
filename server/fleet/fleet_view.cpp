#include "fleet/fleet_view.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <variant>

namespace armd::fleet {

namespace {

using nlohmann::json;

struct StatusFacts {
    std::string link;
    std::optional<JobSummary> job;
    std::optional<std::string> page_url;
};
struct ObjectId {
    std::int64_t id;
};
// What one message says, read before anything is changed, so a bad message changes nothing.
using Change = std::variant<Presence, StatusFacts, JobSummary, Counts, ObjectId>;

constexpr std::array<std::string_view, 5> kLeaves = {"online", "status", "job", "counts", "objects"};

template <typename... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;

Error bad(std::string why) { return make_error("bad_message", std::move(why)); }

// The member `key` of `object` when it has that kind; null otherwise.
const json* member(const json& object, const char* key, json::value_t kind) {
    const auto it = object.find(key);
    if (it == object.end()) return nullptr;
    if (kind == json::value_t::number_integer ? !it->is_number_integer() : it->type() != kind) return nullptr;
    return &*it;
}

std::optional<std::string> nullable_text(const json& object, const char* key) {
    const json* value = member(object, key, json::value_t::string);
    return value ? std::optional<std::string>(value->get<std::string>()) : std::nullopt;
}

Result<Change> read_online(std::string_view payload) {
    if (payload == "online") return Change{Presence::online};
    if (payload == "offline") return Change{Presence::offline};
    return bad("expected online or offline, got '" + std::string(payload.substr(0, 40)) + "'");
}

Result<JobSummary> read_job(const json& job) {
    const json* id = job.is_object() ? member(job, "id", json::value_t::number_integer) : nullptr;
    const json* mode = id ? member(job, "mode", json::value_t::number_integer) : nullptr;
    const json* status = mode ? member(job, "status", json::value_t::string) : nullptr;
    if (!status) return bad("not a Job: it needs an integer id and mode and a string status");
    return JobSummary{id->get<std::int64_t>(), mode->get<std::int64_t>(), status->get<std::string>(),
                      nullable_text(job, "step")};
}

Result<Change> read_counts(const json& counts) {
    Counts out{};
    for (std::size_t i = 0; i < kCountNames.size(); ++i) {
        const std::string name(kCountNames[i]);
        const json* value = counts.is_object() ? member(counts, name.c_str(), json::value_t::number_integer) : nullptr;
        if (!value) return bad("not Counts: '" + name + "' is not an integer");
        out[i] = value->get<std::int64_t>();
    }
    return Change{out};
}

Result<Change> read_status(const json& status) {
    const json* link = status.is_object() ? member(status, "link", json::value_t::object) : nullptr;
    const json* state = link ? member(*link, "state", json::value_t::string) : nullptr;
    if (!state) return bad("not a Status: it has no link.state");
    StatusFacts facts{state->get<std::string>(), std::nullopt, std::nullopt};
    if (const auto job = status.find("job"); job != status.end() && !job->is_null()) {
        auto read = read_job(*job);
        if (!read) return bad("its job is " + read.error().message);
        facts.job = std::move(read).value();
    }
    if (const json* mqtt = member(status, "mqtt", json::value_t::object)) facts.page_url = nullable_text(*mqtt, "page_url");
    return Change{std::move(facts)};
}

// The cell is in the message as well as in the topic: a message that names another cell is not
// this cell's, whatever topic it came on.
Result<Change> read_object(const json& message, std::string_view cell) {
    const json* named = message.is_object() ? member(message, "cell", json::value_t::string) : nullptr;
    const json* object = named ? member(message, "object", json::value_t::object) : nullptr;
    const json* id = object ? member(*object, "id", json::value_t::number_integer) : nullptr;
    if (!id) return bad("not an MqttObjectMessage: it needs a string cell and an object with an integer id");
    if (named->get<std::string>() != cell) return bad("names cell '" + named->get<std::string>() + "'");
    return Change{ObjectId{id->get<std::int64_t>()}};
}

Result<Change> read_change(std::string_view leaf, std::string_view cell, std::string_view payload) {
    if (leaf == "online") return read_online(payload);
    const json document = json::parse(payload, nullptr, false);
    if (document.is_discarded()) return bad("not JSON");
    if (leaf == "status") return read_status(document);
    if (leaf == "counts") return read_counts(document);
    if (leaf == "objects") return read_object(document, cell);
    auto job = read_job(document);
    if (!job) return job.error();
    return Change{std::move(job).value()};
}

struct Address {
    std::string_view cell;
    std::string_view leaf;
};

// "<prefix>/<cell>/<leaf>" for one of the leaves this view reads; nullopt for any other topic.
std::optional<Address> address_of(std::string_view topic, std::string_view prefix) {
    if (!topic.starts_with(prefix) || topic.substr(prefix.size(), 1) != "/") return std::nullopt;
    const std::string_view rest = topic.substr(prefix.size() + 1);
    const auto slash = rest.find('/');
    if (slash == 0 || slash == std::string_view::npos) return std::nullopt;
    const Address address{rest.substr(0, slash), rest.substr(slash + 1)};
    if (std::ranges::find(kLeaves, address.leaf) == kLeaves.end()) return std::nullopt;
    return address;
}

}  // namespace

Instant Instant::now() { return {std::chrono::steady_clock::now(), std::chrono::system_clock::now()}; }

FleetView::FleetView(std::string topic_prefix) : prefix_(std::move(topic_prefix)) {}

std::vector<std::string> FleetView::subscriptions() const {
    std::vector<std::string> patterns;
    for (const auto leaf : kLeaves) patterns.push_back(prefix_ + "/+/" + std::string(leaf));
    return patterns;
}

Status FleetView::apply(std::string_view topic, std::string_view payload, const Instant& at) {
    const auto address = address_of(topic, prefix_);
    if (!address || payload.empty()) return Ok{};
    auto change = read_change(address->leaf, address->cell, payload);
    if (!change) return bad(std::string(topic) + ": " + change.error().message);
    Cell& target = cell(address->cell);
    CellRow& row = target.row;
    std::visit(Overloaded{
                   [&](Presence presence) { row.presence = presence; },
                   [&](StatusFacts& facts) {
                       row.link = std::move(facts.link);
                       row.job = std::move(facts.job);
                       row.page_url = std::move(facts.page_url);
                   },
                   [&](JobSummary& job) { row.job = std::move(job); },
                   [&](const Counts& counts) { row.counts = counts; },
                   [&](ObjectId object) { count_object(target, object.id, at.steady); },
               },
               *change);
    row.last_seen = at.wall;
    return Ok{};
}

FleetView::Cell& FleetView::cell(std::string_view name) {
    auto it = cells_.find(name);
    if (it == cells_.end()) {
        it = cells_.emplace(std::string(name), Cell{}).first;
        it->second.row.cell = std::string(name);
    }
    return it->second;
}

void FleetView::count_object(Cell& target, std::int64_t id, std::chrono::steady_clock::time_point at) {
    if (!target.seen.insert(id).second) return;
    target.remembered.push_back(id);
    if (target.remembered.size() > kRememberedObjects) {
        target.seen.erase(target.remembered.front());
        target.remembered.pop_front();
    }
    while (!target.arrivals.empty() && target.arrivals.front() <= at - kRateWindow) target.arrivals.pop_front();
    target.arrivals.push_back(at);
}

std::vector<CellRow> FleetView::rows(std::chrono::steady_clock::time_point now) const {
    std::vector<CellRow> rows;
    for (const auto& [name, c] : cells_) {
        CellRow row = c.row;
        const auto first = std::upper_bound(c.arrivals.begin(), c.arrivals.end(), now - kRateWindow);
        row.objects_per_minute = std::distance(first, c.arrivals.end());
        rows.push_back(std::move(row));
    }
    return rows;
}

}  // namespace armd::fleet
