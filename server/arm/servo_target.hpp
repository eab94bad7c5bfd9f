#pragma once
// One servo's part of a group move, as motion plans it and the device sends it: the board
// channel, the pulse it goes to, and how fast.
namespace armd::arm {

struct ServoTarget {
    int channel = 0;
    int pulse_us = 0;
    int speed_us_per_s = 0;  // the channel's S; 0 when the group's T sets the pace, or at once
};

}  // namespace armd::arm
