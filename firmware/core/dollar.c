#include "dollar.h"

#include <string.h>

#include "out.h"
#include "report.h"
#include "scan.h"
#include "settings.h"

static void print_setting(fw_core *c, const FW_ROM char *name, int16_t ch, uint32_t a, int32_t b)
{
    out_begin(c);
    out_str(c, name);
    if (ch >= 0)
        out_u32(c, (uint32_t)ch);
    out_char(c, '=');
    out_u32(c, a);
    if (b >= 0) {
        out_char(c, ',');
        out_u32(c, (uint32_t)b);
    }
    out_end(c);
}

static void print_all(fw_core *c)
{
    for (uint8_t i = 0; i < FW_CHANNELS; i++)
        print_setting(c, FW_STR("$L"), i, c->set.min_us[i], c->set.max_us[i]);
    for (uint8_t i = 0; i < FW_CHANNELS; i++)
        print_setting(c, FW_STR("$C"), i, c->set.current_ma[i], -1);
    print_setting(c, FW_STR("$B"), -1, c->set.budget_ma, -1);
    print_setting(c, FW_STR("$W"), -1, c->set.watchdog_ms, -1);
    print_setting(c, FW_STR("$R"), -1, c->report_ms, -1);
    print_setting(c, FW_STR("$P"), -1, c->push_ir, -1);
    print_setting(c, FW_STR("$K"), -1, c->crc_required, -1);
}

/* "=<value>" to the end of the line. 0 = ok, else the error code. */
static uint8_t scan_value(const char *p, uint32_t *v)
{
    if (*p++ != '=')
        return 3;
    if (!scan_uint(&p, 65535u, v) || *p)
        return 4;
    return 0;
}

/* A channel number then "=": for $L and $C. */
static uint8_t scan_channel(const char **p, uint32_t *ch)
{
    if (!scan_uint(p, 255u, ch))
        return 4;
    return *ch < FW_CHANNELS ? 0 : 5;
}

static uint8_t save(fw_core *c)
{
    return settings_save(&c->hal, &c->set) ? 0 : 10;
}

static uint8_t set_limits(fw_core *c, const char *p)
{
    uint32_t ch, lo, hi;
    uint8_t err = scan_channel(&p, &ch);
    if (err)
        return err;
    if (*p++ != '=')
        return 3;
    if (!scan_uint(&p, 65535u, &lo) || *p++ != ',' || !scan_uint(&p, 65535u, &hi) || *p)
        return 4;
    if (lo < FW_PULSE_MIN_US || hi > FW_PULSE_MAX_US || lo >= hi)
        return 9;
    c->set.min_us[ch] = (uint16_t)lo;
    c->set.max_us[ch] = (uint16_t)hi;
    return save(c);
}

static uint8_t set_current(fw_core *c, const char *p)
{
    uint32_t ch, ma;
    uint8_t err = scan_channel(&p, &ch);
    if (!err)
        err = scan_value(p, &ma);
    if (err)
        return err;
    if (ma > 5000u)
        return 9;
    c->set.current_ma[ch] = (uint16_t)ma;
    return save(c);
}

/* $B, $W, $R, $P, $K: one letter, one value. */
static uint8_t set_scalar(fw_core *c, char name, const char *p, uint32_t now_ms)
{
    uint32_t v;
    uint8_t err = scan_value(p, &v);
    if (err)
        return err;
    switch (name) {
    case 'B':
        if (v > 20000u)
            return 9;
        c->set.budget_ma = (uint16_t)v;
        return save(c);
    case 'W':
        if ((v != 0 && v < 100u) || v > 60000u)
            return 9;
        c->set.watchdog_ms = (uint16_t)v;
        return save(c);
    case 'R':
        if ((v != 0 && v < 20u) || v > 60000u)
            return 9;
        c->report_ms = (uint16_t)v;
        c->last_report_ms = now_ms;
        return 0;
    case 'P':
    case 'K':
        if (v > 1u)
            return 9;
        *(name == 'P' ? &c->push_ir : &c->crc_required) = (uint8_t)v;
        return 0;
    default:
        return 3;
    }
}

uint8_t dollar_execute(fw_core *c, const char *text, uint32_t now_ms)
{
    if (!strcmp(text, "$")) {
        print_all(c);
        return 0;
    }
    if (!strcmp(text, "X")) {
        c->lock = FW_IDLE;
        return 0;
    }
    if (!strcmp(text, "RST")) {
        settings_defaults(&c->set);
        return save(c);
    }
    if (!strcmp(text, "I")) {
        report_banner(c);
        return 0;
    }
    if (*text == 'L')
        return set_limits(c, text + 1);
    if (*text == 'C')
        return set_current(c, text + 1);
    return *text ? set_scalar(c, *text, text + 1, now_ms) : 3;
}
