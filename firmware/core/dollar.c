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

/* "=<value>" to the end of the line. */
static fw_status scan_value(const char *p, uint32_t *v)
{
    if (*p++ != '=')
        return FW_ERR_UNKNOWN_COMMAND;
    if (!scan_uint(&p, 65535u, v) || *p)
        return FW_ERR_MALFORMED;
    return FW_OK;
}

/* A channel number then "=": for $L and $C. */
static fw_status scan_channel(const char **p, uint32_t *ch)
{
    if (!scan_uint(p, 255u, ch))
        return FW_ERR_MALFORMED;
    return *ch < FW_CHANNELS ? FW_OK : FW_ERR_CHANNEL;
}

static fw_status save(fw_core *c)
{
    return settings_save(&c->hal, &c->set) ? FW_OK : FW_ERR_EEPROM;
}

static fw_status set_limits(fw_core *c, const char *p)
{
    uint32_t ch, lo, hi;
    fw_status err = scan_channel(&p, &ch);
    if (err != FW_OK)
        return err;
    if (*p++ != '=')
        return FW_ERR_UNKNOWN_COMMAND;
    if (!scan_uint(&p, 65535u, &lo) || *p++ != ',' || !scan_uint(&p, 65535u, &hi) || *p)
        return FW_ERR_MALFORMED;
    if (lo < FW_PULSE_MIN_US || hi > FW_PULSE_MAX_US || lo >= hi)
        return FW_ERR_SETTING;
    c->set.min_us[ch] = (uint16_t)lo;
    c->set.max_us[ch] = (uint16_t)hi;
    return save(c);
}

static fw_status set_current(fw_core *c, const char *p)
{
    uint32_t ch, ma;
    fw_status err = scan_channel(&p, &ch);
    if (err == FW_OK)
        err = scan_value(p, &ma);
    if (err != FW_OK)
        return err;
    if (ma > 5000u)
        return FW_ERR_SETTING;
    c->set.current_ma[ch] = (uint16_t)ma;
    return save(c);
}

/* $B, $W, $R, $P, $K: one letter, one value. */
static fw_status set_scalar(fw_core *c, char name, const char *p, uint32_t now_ms)
{
    uint32_t v;
    fw_status err = scan_value(p, &v);
    if (err != FW_OK)
        return err;
    switch (name) {
    case 'B':
        if (v > 20000u)
            return FW_ERR_SETTING;
        c->set.budget_ma = (uint16_t)v;
        return save(c);
    case 'W':
        if ((v != 0 && v < 100u) || v > 60000u)
            return FW_ERR_SETTING;
        c->set.watchdog_ms = (uint16_t)v;
        return save(c);
    case 'R':
        if ((v != 0 && v < 20u) || v > 60000u)
            return FW_ERR_SETTING;
        c->report_ms = (uint16_t)v;
        c->last_report_ms = now_ms;
        return FW_OK;
    case 'P':
    case 'K':
        if (v > 1u)
            return FW_ERR_SETTING;
        *(name == 'P' ? &c->push_ir : &c->crc_required) = (uint8_t)v;
        return FW_OK;
    default:
        return FW_ERR_UNKNOWN_COMMAND;
    }
}

fw_status dollar_execute(fw_core *c, const char *text, uint32_t now_ms)
{
    if (!strcmp(text, "$")) {
        print_all(c);
        return FW_OK;
    }
    if (!strcmp(text, "X")) {
        c->lock = FW_IDLE;
        return FW_OK;
    }
    if (!strcmp(text, "RST")) {
        settings_defaults(&c->set);
        return save(c);
    }
    if (!strcmp(text, "I")) {
        report_banner(c);
        return FW_OK;
    }
    if (*text == 'L')
        return set_limits(c, text + 1);
    if (*text == 'C')
        return set_current(c, text + 1);
    return *text ? set_scalar(c, *text, text + 1, now_ms) : FW_ERR_UNKNOWN_COMMAND;
}
