#include "ir.h"

#include <avr/io.h>

#define PERIOD_MS 38u

static uint32_t started_ms;
static uint8_t converting;

void ir_init(void)
{
    ADMUX = _BV(REFS0);                                /* AVcc reference, channel 0 */
    ADCSRA = _BV(ADEN) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0); /* clk/128 = 125 kHz */
    DIDR0 = _BV(ADC0D);
}

uint8_t ir_poll(uint32_t now_ms, uint16_t *raw, uint32_t *at_ms)
{
    if (converting) {
        if (ADCSRA & _BV(ADSC))
            return 0;
        converting = 0;
        *raw = ADC;
        *at_ms = started_ms;
        return 1;
    }
    if (now_ms - started_ms >= PERIOD_MS) {
        started_ms = now_ms;
        converting = 1;
        ADCSRA |= _BV(ADSC);
    }
    return 0;
}
