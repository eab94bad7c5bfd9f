/* Six sequential servo pulses per 20 ms frame from Timer1 at 0.5 µs per tick. */
#ifndef ARMFW_SERVO_H
#define ARMFW_SERVO_H

#include <stdint.h>

void servo_init(void);
/* Pulse width in half-µs from the next frame on; 0 = no pulse. */
void servo_set(uint8_t ch, uint16_t half_us);
/* How many frames began since the last call. */
uint8_t servo_frames_begun(void);

#endif
