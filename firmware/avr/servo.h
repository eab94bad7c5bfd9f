/* Six sequential servo pulses per 20 ms frame from Timer1 at 0.5 µs per tick. */
#ifndef ARMFW_SERVO_H
#define ARMFW_SERVO_H

#include <stdint.h>

void servo_init(void);
/* Pulse width in half-µs from the next frame on; 0 = no pulse. A held channel ignores it. */
void servo_set(uint8_t ch, uint16_t half_us);
/* With interrupts off (the emergency stop, from the receive interrupt): every channel keeps the
 * width it carries in the frame being sent, whatever the main loop sets, until released. */
void servo_hold_all(void);
/* Hands a held channel back to servo_set; returns the width it is held at. */
uint16_t servo_release(uint8_t ch);
/* How many frames began since the last call. */
uint8_t servo_frames_begun(void);

#endif
