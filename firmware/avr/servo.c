/* Timer1 runs free (normal mode) at clk/8, 0.5 µs ticks. A frame is 40000 ticks from
 * frame_at; every time is 16-bit and wraps with the counter. Channel i owns a 3 ms slot
 * starting SLOT0 + i * SLOT into the frame; its pulse rises at the slot start and falls width
 * ticks later, so every channel's period is exactly one frame.
 *
 * Jitter: another interrupt (UART, millis) may delay this ISR's entry by a few µs. So the
 * compare match is set LEAD ticks before each edge, and the ISR, with interrupts off, spins on
 * TCNT1 to the edge itself. The delay is absorbed as long as it is shorter than LEAD, and both
 * edges of a pulse leave through the same code path, so their offsets cancel. */
#include "servo.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "../core/fw_core.h"
#include "pins.h"

#define FRAME_TICKS 40000u
#define SLOT0 400u
#define SLOT 6000u
/* 50 µs: longer than any other ISR here, shorter than any gap between edges, < 128 ticks. */
#define LEAD 100u

_Static_assert(sizeof servo_pins / sizeof servo_pins[0] == FW_CHANNELS, "one pin per channel");
_Static_assert(SLOT0 + (FW_CHANNELS - 1) * SLOT + SLOT < FRAME_TICKS, "slots fit the frame");
_Static_assert(SLOT0 > LEAD, "the first compare of a frame lies inside it");
_Static_assert(LEAD < 128u, "the spin compares 8-bit counter values");

static volatile uint16_t pending[FW_CHANNELS];
static volatile uint8_t held; /* a bit per channel */
static uint16_t width[FW_CHANNELS];
static uint8_t edge_index; /* 2 * channel, + 1 for the falling edge */
static uint16_t frame_at; /* when the current frame began */
static uint16_t edge_at;
static volatile uint8_t frames_begun;

void servo_init(void)
{
    for (uint8_t i = 0; i < FW_CHANNELS; i++) {
        *servo_pins[i].port &= (uint8_t)~servo_pins[i].mask;
        *servo_pins[i].ddr |= servo_pins[i].mask;
    }
    frame_at = 0;
    edge_at = SLOT0;
    TCNT1 = 0;
    OCR1A = SLOT0 - LEAD;
    TIFR1 = _BV(OCF1A);
    TCCR1A = 0;
    TCCR1B = _BV(CS11); /* normal mode, clk/8 */
    TIMSK1 = _BV(OCIE1A);
}

void servo_set(uint8_t ch, uint16_t half_us)
{
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        if (!(held & (1u << ch)))
            pending[ch] = half_us;
    }
}

void servo_hold_all(void)
{
    for (uint8_t i = 0; i < FW_CHANNELS; i++)
        pending[i] = width[i];
    held = (1u << FW_CHANNELS) - 1u;
}

uint16_t servo_release(uint8_t ch)
{
    uint16_t w;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        held &= (uint8_t)~(1u << ch);
        w = pending[ch];
    }
    return w;
}

uint8_t servo_frames_begun(void)
{
    uint8_t n;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        n = frames_begun;
        frames_begun = 0;
    }
    return n;
}

static void begin_frame(void)
{
    for (uint8_t i = 0; i < FW_CHANNELS; i++)
        width[i] = pending[i];
    if (frames_begun < 255u)
        frames_begun++;
}

/* A channel without a pulse still gets its falling-edge event, at a nominal width, so the
 * compare is never set behind the counter. The core never commands less than 500 µs. */
static uint16_t edge_time(uint8_t index)
{
    uint8_t ch = index >> 1;
    uint16_t start = frame_at + SLOT0 + ch * SLOT;
    if (!(index & 1u))
        return start;
    return start + (width[ch] ? width[ch] : 2u * 1500u);
}

ISR(TIMER1_COMPA_vect)
{
    if (edge_index == 0)
        begin_frame();
    uint8_t ch = edge_index >> 1;
    const __flash servo_pin *pin = &servo_pins[ch];
    uint8_t on = !(edge_index & 1u) && width[ch];
    /* Only TCNT1L: the edge is less than 128 ticks ahead, an 8-bit difference suffices, the
     * loop is shorter (finer edges), and simavr 1.6 does not latch TCNT1H on this read. */
    uint8_t at = (uint8_t)edge_at;
    while ((int8_t)(TCNT1L - at) < 0) {
    }
    if (on)
        *pin->port |= pin->mask;
    else
        *pin->port &= (uint8_t)~pin->mask;
    if (++edge_index == 2u * FW_CHANNELS) {
        edge_index = 0;
        frame_at += FRAME_TICKS;
    }
    edge_at = edge_time(edge_index);
    OCR1A = edge_at - LEAD;
}
