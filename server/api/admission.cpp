#include "api/admission.hpp"

#include <unordered_map>

namespace armd::api {

namespace {

bool counts_against_peer(Standing standing) {
    return standing == Standing::anonymous || standing == Standing::anonymous_busy;
}

}  // namespace

Admission::Verdict Admission::admit(const std::string& peer, const Limits& limits, Clock::time_point now) {
    std::size_t anonymous_here = 0;
    std::optional<std::uint64_t> oldest_here;
    for (const auto& [id, entry] : entries_) {
        if (entry.peer != peer || now - entry.since < limits.anonymous_grace) continue;
        const auto session = entry.session.lock();
        if (!session) continue;
        const Standing standing = session->standing();
        if (!counts_against_peer(standing)) continue;
        ++anonymous_here;
        if (standing == Standing::anonymous && !oldest_here) oldest_here = id;
    }
    if (anonymous_here >= limits.max_anonymous_per_peer) {
        if (!oldest_here) return Verdict::refused_peer;
        displace(*oldest_here);
        return Verdict::displaced_peer;
    }
    if (entries_.size() < limits.max_connections) return Verdict::admitted;
    const auto victim = global_victim();
    if (!victim) return Verdict::refused_full;
    displace(*victim);
    return Verdict::displaced_global;
}

// The address holding most unauthenticated connections pays first, so a flood from a few
// addresses recycles its own slots rather than the one connection of a page that just opened.
std::optional<std::uint64_t> Admission::global_victim() {
    std::vector<std::pair<std::uint64_t, Standing>> standings;
    standings.reserve(entries_.size());
    std::unordered_map<std::string_view, std::size_t> anonymous_by_peer;
    for (const auto& [id, entry] : entries_) {
        const auto session = entry.session.lock();
        if (!session) continue;
        const Standing standing = session->standing();
        standings.emplace_back(id, standing);
        if (counts_against_peer(standing)) ++anonymous_by_peer[entry.peer];
    }
    std::optional<std::uint64_t> victim;
    std::size_t heaviest = 0;
    std::optional<std::uint64_t> oldest_idle;
    for (const auto& [id, standing] : standings) {
        if (standing == Standing::idle && !oldest_idle) oldest_idle = id;
        if (standing != Standing::anonymous) continue;
        const std::size_t held = anonymous_by_peer[entries_.at(id).peer];
        if (held > heaviest) {
            heaviest = held;
            victim = id;
        }
    }
    return victim ? victim : oldest_idle;
}

void Admission::displace(std::uint64_t id) {
    const auto entry = entries_.find(id);
    const auto session = entry->second.session.lock();
    // Out of the table first: the newcomer's slot is free now, whenever the socket's ops end.
    entries_.erase(entry);
    if (session) session->displace();
}

std::uint64_t Admission::add(const std::shared_ptr<Session>& session, std::string peer, Clock::time_point now) {
    const std::uint64_t id = next_id_++;
    entries_.emplace(id, Entry{session, std::move(peer), now});
    return id;
}

void Admission::remove(std::uint64_t id) { entries_.erase(id); }

std::vector<std::shared_ptr<Session>> Admission::sessions() const {
    std::vector<std::shared_ptr<Session>> out;
    for (const auto& [id, entry] : entries_) {
        if (auto session = entry.session.lock()) out.push_back(std::move(session));
    }
    return out;
}

}  // namespace armd::api
