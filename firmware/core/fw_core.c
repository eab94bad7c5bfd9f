/* Entry points: byte-level line assembly and real-time bytes, frames, IR samples. */
#include "fw_core.h"

#include <string.h>

#include "line.h"
#include "motion.h"
#include "report.h"
#include "settings.h"

#define RT_ESTOP '!'
#define RT_STATUS '?'
#define RT_CANCEL 0x18

uint16_t fw_core_size(void)
{
    return sizeof(fw_core);
}

void fw_init(fw_core *core, const fw_hal *hal, fw_reset_cause cause, uint32_t now_ms)
{
    memset(core, 0, sizeof *core);
    core->hal = *hal;
    core->cause = cause <= FW_RESET_UNKNOWN ? cause : FW_RESET_UNKNOWN;
    core->last_rx_ms = now_ms;
    settings_load(&core->hal, &core->set);
    report_banner(core);
}

static void clear_line(fw_core *c)
{
    c->len = 0;
    c->overflow = 0;
    c->bad_char = 0;
}

static void end_line(fw_core *c, uint32_t now_ms)
{
    if (c->overflow)
        report_error(c, FW_ERR_LINE_TOO_LONG, FW_NO_SEQ);
    else if (c->bad_char)
        report_error(c, FW_ERR_MALFORMED, FW_NO_SEQ);
    else if (c->len)
        line_execute(c, now_ms);
    clear_line(c);
}

bool fw_rt_estop(uint8_t *previous, uint8_t byte)
{
    const bool stop = byte == RT_ESTOP && *previous == RT_ESTOP;
    /* A third '!' starts a new pair. */
    *previous = stop ? 0 : byte;
    return stop;
}

void fw_estop(fw_core *core)
{
    for (uint8_t i = 0; i < FW_CHANNELS; i++)
        motion_held_at(core, i, core->hal.release_held(core->hal.ctx, i));
    core->lock = FW_ESTOP;
    report_alarm(core, FW_ESTOP);
}

void fw_rx(fw_core *core, uint8_t byte, uint32_t now_ms)
{
    core->last_rx_ms = now_ms;
    switch (byte) {
    case RT_ESTOP:
        /* A line with a '!' in it was cut by a stop or damaged on the way: it is refused
           (error:4), and sent again. */
        if (core->len)
            core->bad_char = 1;
        return;
    case RT_STATUS:
        report_status(core, now_ms);
        return;
    case RT_CANCEL:
        clear_line(core);
        return;
    case '\r':
    case '\n':
        end_line(core, now_ms);
        return;
    default:
        break;
    }
    if (byte < 0x20 || byte > 0x7E)
        core->bad_char = 1;
    else if (core->len < FW_LINE_MAX)
        core->line[core->len++] = (char)byte;
    else
        core->overflow = 1;
}

/* No byte from the host for $W ms while something moves: the host is gone, stop. */
static void host_watchdog(fw_core *c, uint32_t now_ms)
{
    if (!c->set.watchdog_ms || c->lock != FW_IDLE || !motion_any_moving(c))
        return;
    if (now_ms - c->last_rx_ms < c->set.watchdog_ms)
        return;
    motion_hold_all(c);
    c->lock = FW_ALARM;
    report_alarm(c, FW_ALARM);
}

void fw_frame(fw_core *core, uint32_t now_ms)
{
    host_watchdog(core, now_ms);
    motion_frame(core);
    if (core->report_ms && now_ms - core->last_report_ms >= core->report_ms) {
        core->last_report_ms = now_ms;
        report_status(core, now_ms);
    }
}

void fw_ir_sample(fw_core *core, uint16_t raw, uint32_t now_ms)
{
    core->ir_raw = raw;
    core->ir_ms = now_ms;
    if (core->push_ir)
        report_ir(core);
}
