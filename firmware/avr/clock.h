/* Milliseconds since start, from Timer0. */
#ifndef ARMFW_CLOCK_H
#define ARMFW_CLOCK_H

#include <stdint.h>

void clock_init(void);
uint32_t clock_ms(void);

#endif
