#pragma once
// How long the firmware takes over a group (docs/protocol.md, firmware/core/group.c): each
// channel's ramp is its distance over its S, rounded up to whole milliseconds so S is never
// exceeded; the group lasts the longest of those and T, in whole 20 ms servo frames, at least one.
namespace armd::motion {

inline constexpr int kServoFrameMs = 20;

int ramp_ms(int distance_us, int speed_us_per_s);

int group_ms(int longest_ramp_ms);

}  // namespace armd::motion
