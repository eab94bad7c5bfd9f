#pragma once
// What changed, delivered with each state snapshot.
#include <string>

namespace armd::device {

enum class EventKind {
    link,         // link state or its reason
    board_reset,  // a banner in the middle of a session: the board restarted, settings resent
    status,       // a status report (pulses, moving flags, firmware state)
    ir_sample,
    alarm,        // ALARM:<code> from the firmware
    counters      // bad CRC, timeouts, firmware errors
};

struct DeviceEvent {
    EventKind kind;
    std::string detail;
};

}  // namespace armd::device
