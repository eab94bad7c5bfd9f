# Pure motion planning: goals to timed group moves under servo speeds and the current budget.
# No I/O, no clocks, no device (docs/motion.md).
add_library(armd_motion STATIC
    cartesian_path.cpp
    channel_pulses.cpp
    group_timing.cpp
    joint_move.cpp
    keep_out.cpp
    keep_out_path.cpp
    motion_model.cpp
    motion_plan.cpp
    pick_place.cpp
    power_schedule.cpp)
target_link_libraries(armd_motion PUBLIC armd_arm armd_common)
armd_warnings(armd_motion)
