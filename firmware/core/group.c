#include "group.h"

#include <stdbool.h>

#include "motion.h"
#include "scan.h"

typedef struct {
    uint8_t n;
    bool bad_channel;
    uint8_t ch[FW_CHANNELS];
    uint16_t pulse_us[FW_CHANNELS];
    uint16_t speed[FW_CHANNELS]; /* µs per second; 0 = none */
    uint32_t time_ms;
} group;

static bool named(const group *g, uint32_t ch)
{
    for (uint8_t i = 0; i < g->n; i++)
        if (g->ch[i] == ch)
            return true;
    return false;
}

/* One "#<ch>P<µs>[S<µs/s>]"; p points at '#'. False if it is malformed. */
static bool parse_channel(group *g, const char **p)
{
    uint32_t ch, pulse, speed = 0;
    (*p)++;
    if (!scan_uint(p, 65535u, &ch))
        return false;
    scan_spaces(p);
    if (**p != 'P')
        return false;
    (*p)++;
    if (!scan_uint(p, 65535u, &pulse))
        return false;
    scan_spaces(p);
    if (**p == 'S') {
        (*p)++;
        if (!scan_uint(p, 65535u, &speed) || speed == 0)
            return false;
    }
    if (ch >= FW_CHANNELS) {
        g->bad_channel = true;
        return true;
    }
    if (named(g, ch))
        return false;
    g->ch[g->n] = (uint8_t)ch;
    g->pulse_us[g->n] = (uint16_t)pulse;
    g->speed[g->n] = (uint16_t)speed;
    g->n++;
    return true;
}

static bool parse(group *g, const char *p)
{
    for (;;) {
        scan_spaces(&p);
        if (*p != '#')
            break;
        if (!parse_channel(g, &p))
            return false;
    }
    if (*p == 'T') {
        p++;
        if (!scan_uint(&p, 65535u, &g->time_ms))
            return false;
        scan_spaces(&p);
    }
    return *p == '\0' && (g->n > 0 || g->bad_channel);
}

static fw_status check_locked_and_limits(const fw_core *c, const group *g)
{
    for (uint8_t i = 0; i < g->n; i++) {
        uint16_t p = g->pulse_us[i];
        if (p == 0)
            continue;
        if (c->lock != FW_IDLE)
            return FW_ERR_LOCKED;
        if (p < c->set.min_us[g->ch[i]] || p > c->set.max_us[g->ch[i]])
            return FW_ERR_LIMITS;
    }
    return FW_OK;
}

/* Whether a channel will be moving once the group is applied. */
static bool moving_after(const fw_core *c, const group *g, uint8_t ch)
{
    for (uint8_t i = 0; i < g->n; i++)
        if (g->ch[i] == ch)
            return g->pulse_us[i] != 0 && c->ch[ch].pulse != 2u * g->pulse_us[i];
    return motion_moving(c, ch);
}

static bool within_budget(const fw_core *c, const group *g)
{
    uint32_t total = 0;
    for (uint8_t ch = 0; ch < FW_CHANNELS; ch++)
        if (moving_after(c, g, ch))
            total += c->set.current_ma[ch];
    return total <= c->set.budget_ma;
}

/* The group's duration: the longest of T and each known channel's distance over its S. */
static uint32_t duration_ms(const fw_core *c, const group *g)
{
    uint32_t ms = g->time_ms;
    for (uint8_t i = 0; i < g->n; i++) {
        uint16_t now = c->ch[g->ch[i]].pulse;
        if (g->speed[i] == 0 || now == 0 || g->pulse_us[i] == 0)
            continue;
        int32_t delta = (int32_t)2 * g->pulse_us[i] - now;
        uint32_t half_us = (uint32_t)(delta < 0 ? -delta : delta);
        /* half-µs * 500 / (µs/s) = ms, rounded up so S is never exceeded */
        uint32_t d = (half_us * 500u + g->speed[i] - 1u) / g->speed[i];
        if (d > ms)
            ms = d;
    }
    return ms;
}

fw_status group_execute(fw_core *c, const char *text)
{
    group g = {0};
    if (!parse(&g, text))
        return FW_ERR_MALFORMED;
    if (g.bad_channel)
        return FW_ERR_CHANNEL;
    fw_status err = check_locked_and_limits(c, &g);
    if (err != FW_OK)
        return err;
    if (!within_budget(c, &g))
        return FW_ERR_BUDGET;
    uint32_t steps = (duration_ms(c, &g) + FW_FRAME_MS - 1u) / FW_FRAME_MS;
    if (steps == 0)
        steps = 1;
    for (uint8_t i = 0; i < g.n; i++) {
        if (g.pulse_us[i] == 0)
            motion_limp(c, g.ch[i]);
        else
            motion_start(c, g.ch[i], (uint16_t)(2u * g.pulse_us[i]), steps);
    }
    return FW_OK;
}
