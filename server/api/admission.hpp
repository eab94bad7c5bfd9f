#pragma once
// Internal: who gets a connection slot (docs/server.md "Connections"). An address may hold only
// so many connections that have not presented the token (counting those older than a grace
// period); at the cap its own oldest such one gives way to its newcomer. At the global limit the newcomer takes the slot of the oldest
// unauthenticated connection of the address holding most of them, else of the oldest idle
// authenticated one; the lease holder's connections, token WebSockets and requests being handled
// never give way. Accepting never stops: a newcomer nobody can make room for is closed at once.
// Beast-free bookkeeping over the Session interface.
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "api/config.hpp"

namespace armd::api {

// How readily a connection gives its slot up to a newcomer.
enum class Standing {
    anonymous,       // no token presented yet: gives way first; counts against its address's cap
    anonymous_busy,  // the same with a request being handled: counts, but is let finish
    idle,            // authenticated, between requests: gives way once no anonymous one can
    kept,            // the lease holder's, a token WebSocket, an authenticated request in hand
};

// A connection the server can ask to wind down (stop) or to give up its slot (displace).
class Session {
public:
    virtual ~Session() = default;
    virtual void shutdown() = 0;
    // Not const: asking the lease whether an id still holds it may expire the lease.
    virtual Standing standing() = 0;
    // Closes the connection at once, unanswered: its slot went to a newcomer.
    virtual void displace() = 0;
};

class Admission {
public:
    using Clock = std::chrono::steady_clock;
    enum class Verdict { admitted, displaced_peer, displaced_global, refused_peer, refused_full };

    // Makes room for a newcomer from `peer`, displacing one connection if a limit is reached.
    // A refused newcomer must be closed; an admitted one is then added.
    Verdict admit(const std::string& peer, const Limits& limits, Clock::time_point now);
    std::uint64_t add(const std::shared_ptr<Session>& session, std::string peer, Clock::time_point now);
    // Idempotent: a displaced session leaves at once and again when it ends.
    void remove(std::uint64_t id);
    std::size_t size() const { return entries_.size(); }
    std::vector<std::shared_ptr<Session>> sessions() const;

private:
    struct Entry {
        std::weak_ptr<Session> session;
        std::string peer;
        Clock::time_point since;
    };

    std::optional<std::uint64_t> global_victim();
    void displace(std::uint64_t id);

    std::map<std::uint64_t, Entry> entries_;  // ids grow with every connection: oldest first
    std::uint64_t next_id_ = 1;
};

}  // namespace armd::api
