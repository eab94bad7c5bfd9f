#include "motion.h"

static void output(fw_core *c, uint8_t ch, uint16_t pulse)
{
    if (c->ch[ch].pulse == pulse)
        return;
    c->ch[ch].pulse = pulse;
    c->hal.set_pulse(c->hal.ctx, ch, pulse);
}

bool motion_moving(const fw_core *c, uint8_t ch)
{
    return c->ch[ch].steps != 0;
}

bool motion_any_moving(const fw_core *c)
{
    for (uint8_t i = 0; i < FW_CHANNELS; i++)
        if (motion_moving(c, i))
            return true;
    return false;
}

void motion_start(fw_core *c, uint8_t ch, uint16_t target, uint32_t steps)
{
    fw_channel *m = &c->ch[ch];
    if (m->pulse == target) {
        m->steps = 0;
        return;
    }
    if (m->pulse == 0) {
        /* Held as moving until the next frame, when the servo first gets the pulse. */
        output(c, ch, target);
        steps = 1;
    }
    m->start = m->pulse;
    m->target = target;
    m->step = 0;
    m->steps = steps;
}

void motion_limp(fw_core *c, uint8_t ch)
{
    c->ch[ch].steps = 0;
    output(c, ch, 0);
}

void motion_hold_all(fw_core *c)
{
    for (uint8_t i = 0; i < FW_CHANNELS; i++)
        c->ch[i].steps = 0;
}

void motion_held_at(fw_core *c, uint8_t ch, uint16_t pulse)
{
    c->ch[ch].steps = 0;
    c->ch[ch].pulse = pulse;
}

static void advance(fw_core *c, uint8_t ch)
{
    fw_channel *m = &c->ch[ch];
    m->step++;
    int32_t delta = (int32_t)m->target - (int32_t)m->start;
    /* |delta| <= 4000 half-µs and steps <= 100000, so the product fits in 32 bits. */
    output(c, ch, (uint16_t)(m->start + delta * (int32_t)m->step / (int32_t)m->steps));
    if (m->step >= m->steps)
        m->steps = 0;
}

void motion_frame(fw_core *c)
{
    for (uint8_t i = 0; i < FW_CHANNELS; i++)
        if (motion_moving(c, i))
            advance(c, i);
}
