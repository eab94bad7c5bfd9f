/* Per-channel ramps in half-µs. A ramp of n steps advances one step per servo frame, so every
 * channel started in the same group starts and finishes in the same frames. */
#ifndef FW_MOTION_H
#define FW_MOTION_H

#include <stdbool.h>

#include "fw_state.h"

bool motion_moving(const fw_core *c, uint8_t ch);
bool motion_any_moving(const fw_core *c);
/* Ramp from the present pulse to target over steps frames (>= 1). A channel with no known
 * position jumps: the next frame carries the target. A channel already there stops. */
void motion_start(fw_core *c, uint8_t ch, uint16_t target, uint32_t steps);
void motion_limp(fw_core *c, uint8_t ch);
/* Every channel stops where it is now. */
void motion_hold_all(fw_core *c);
/* The channel stopped at the pulse the board holds it at. */
void motion_held_at(fw_core *c, uint8_t ch, uint16_t pulse);
void motion_frame(fw_core *c);

#endif
