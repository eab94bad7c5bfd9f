/* The Sharp GP2Y0A21 on A0, sampled at its own ~38 ms update period. */
#ifndef ARMFW_IR_H
#define ARMFW_IR_H

#include <stdint.h>

void ir_init(void);
/* Starts a conversion when one is due; 1 when a new sample is in *raw, taken at *at_ms. */
uint8_t ir_poll(uint32_t now_ms, uint16_t *raw, uint32_t *at_ms);

#endif
