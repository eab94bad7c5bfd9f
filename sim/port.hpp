#pragma once
// A way in to the simulated board from outside: a pty or a TCP port. An Arduino resets when its
// USB adapter's DTR line rises, which a port reports as `reset_pulse`; the simulator resets the
// board then.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace armd::sim {

struct PortHandlers {
    std::function<void()> reset_pulse;
    std::function<void(std::string_view)> received;
    std::function<void()> closed;
};

class Port {
public:
    virtual ~Port() = default;
    virtual void set_handlers(PortHandlers handlers) = 0;
    virtual void send(std::string_view bytes) = 0;
    virtual bool is_open() const = 0;
    // Unplugged: the client's connection breaks and no new one is possible until plugged again.
    virtual void set_unplugged(bool unplugged) = 0;
    // Where clients connect, for people: a pty path or 127.0.0.1:port.
    virtual std::string address() const = 0;
    // The speed the client set its end of the line to; none where there is no line (TCP).
    virtual std::optional<std::uint32_t> client_baud() const = 0;
};

}  // namespace armd::sim
