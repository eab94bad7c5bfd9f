#include "clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

static volatile uint32_t ms;

void clock_init(void)
{
    TCCR0A = _BV(WGM01);            /* CTC */
    OCR0A = F_CPU / 64u / 1000u - 1u; /* clk/64: 250 ticks per ms */
    TCCR0B = _BV(CS01) | _BV(CS00);
    TIMSK0 = _BV(OCIE0A);
}

uint32_t clock_ms(void)
{
    uint32_t now;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { now = ms; }
    return now;
}

ISR(TIMER0_COMPA_vect)
{
    ms++;
}
