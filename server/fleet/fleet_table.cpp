#include "fleet/fleet_table.hpp"

#include <algorithm>

#include "common/time_text.hpp"

namespace armd::fleet {

namespace {

using Line = std::vector<std::string>;
constexpr const char* kUnknown = "-";

std::string presence_text(Presence presence) {
    switch (presence) {
        case Presence::online: return "online";
        case Presence::offline: return "offline";
        case Presence::unknown: break;
    }
    return "?";
}

std::string job_text(const std::optional<JobSummary>& job) {
    if (!job) return kUnknown;
    std::string text = "#" + std::to_string(job->id) + " " + job->status;
    if (job->step) text += " " + *job->step;
    return text + " (mode " + std::to_string(job->mode) + ")";
}

// "12:04:31Z": the day is today's for any cell worth watching.
std::string time_of_day(std::chrono::system_clock::time_point at) {
    const std::string iso = iso_text(std::chrono::time_point_cast<std::chrono::microseconds>(at));
    return iso.substr(11, 8) + "Z";
}

Line header() {
    Line line = {"cell", "online", "link", "job", "obj/min"};
    line.insert(line.end(), kCountNames.begin(), kCountNames.end());
    line.insert(line.end(), {"last seen", "page"});
    return line;
}

Line cell_line(const CellRow& row) {
    Line line = {row.cell, presence_text(row.presence), row.link.value_or(kUnknown), job_text(row.job),
                 std::to_string(row.objects_per_minute)};
    for (std::size_t i = 0; i < kCountNames.size(); ++i)
        line.push_back(row.counts ? std::to_string((*row.counts)[i]) : kUnknown);
    line.push_back(time_of_day(row.last_seen));
    line.push_back(row.page_url.value_or(kUnknown));
    return line;
}

std::string broker_line(const BrokerState& broker) {
    if (broker.connected) return "broker " + broker.url + ": connected\n";
    return "broker " + broker.url + ": not connected" + (broker.last_error ? " (" + *broker.last_error + ")" : "") + "\n";
}

std::string layout(const std::vector<Line>& lines) {
    std::vector<std::size_t> widths(lines.front().size(), 0);
    for (const auto& line : lines) {
        for (std::size_t i = 0; i < line.size(); ++i) widths[i] = std::max(widths[i], line[i].size());
    }
    std::string out;
    for (const auto& line : lines) {
        std::string text;
        for (std::size_t i = 0; i < line.size(); ++i) text += line[i] + std::string(widths[i] - line[i].size() + 2, ' ');
        text.erase(text.find_last_not_of(' ') + 1);
        out += text + "\n";
    }
    return out;
}

}  // namespace

std::string render_table(const Snapshot& snapshot) {
    std::string out = broker_line(snapshot.broker);
    if (snapshot.cells.empty()) return out + "no cell has published yet\n";
    std::vector<Line> lines = {header()};
    for (const auto& row : snapshot.cells) lines.push_back(cell_line(row));
    return out + layout(lines);
}

}  // namespace armd::fleet
