#include "report.h"

#include "motion.h"
#include "out.h"

#define SPELL_(x) #x
#define SPELL(x) SPELL_(x)

/* In fw_reset_cause order. */
static const FW_ROM char reset_names[] = "power\0external\0brownout\0watchdog\0unknown";

/* Indexed by fw_status: the list's order is the codes' order, which the asserts hold. */
#define STATUS_TEXT(name, code, text) text "\0"
static const FW_ROM char status_texts[] = FW_STATUS_LIST(STATUS_TEXT);
#define STATUS_AT(name, code, text) name##_AT,
enum { FW_STATUS_LIST(STATUS_AT) };
#define STATUS_IN_ORDER(name, code, text) _Static_assert((int)name == (int)name##_AT, #name " in code order");
FW_STATUS_LIST(STATUS_IN_ORDER)

void report_banner(fw_core *c)
{
    out_begin(c);
    out_str(c, FW_STR("ARMFW " FW_VERSION " proto "));
    out_u32(c, FW_PROTOCOL);
    out_str(c, FW_STR(" ch "));
    out_u32(c, FW_CHANNELS);
    out_str(c, FW_STR(" caps crc,seq,ir,wdt,eeprom reset "));
    out_nth(c, reset_names, (uint8_t)c->cause);
    out_end(c);
}

static const FW_ROM char *state_name(const fw_core *c)
{
    if (c->lock == FW_ESTOP)
        return FW_STR("<Estop");
    if (c->lock == FW_ALARM)
        return FW_STR("<Alarm");
    return motion_any_moving(c) ? FW_STR("<Run") : FW_STR("<Idle");
}

void report_status(fw_core *c, uint32_t now_ms)
{
    out_begin(c);
    out_str(c, state_name(c));
    for (uint8_t i = 0; i < FW_CHANNELS; i++) {
        out_str(c, i ? FW_STR(",") : FW_STR("|P:"));
        out_u32(c, c->ch[i].pulse / 2u);
    }
    out_str(c, FW_STR("|M:"));
    for (uint8_t i = 0; i < FW_CHANNELS; i++)
        out_char(c, motion_moving(c, i) ? '1' : '0');
    out_str(c, FW_STR("|IR:"));
    out_u32(c, c->ir_raw);
    out_char(c, ',');
    out_u32(c, c->ir_ms);
    out_str(c, FW_STR("|T:"));
    out_u32(c, now_ms);
    out_char(c, '>');
    out_end(c);
}

void report_ir(fw_core *c)
{
    out_begin(c);
    out_str(c, FW_STR("IR:"));
    out_u32(c, c->ir_raw);
    out_char(c, ',');
    out_u32(c, c->ir_ms);
    out_end(c);
}

void report_alarm(fw_core *c, fw_lock lock)
{
    out_line(c, lock == FW_ESTOP ? FW_STR("ALARM:" SPELL(FW_ALARM_ESTOP) " emergency stop")
                                 : FW_STR("ALARM:" SPELL(FW_ALARM_HOST_WATCHDOG) " host watchdog"));
}

static void seq_suffix(fw_core *c, uint32_t seq)
{
    if (seq == FW_NO_SEQ)
        return;
    out_str(c, FW_STR(" N"));
    out_u32(c, seq);
}

void report_ok(fw_core *c, uint32_t seq)
{
    out_begin(c);
    out_str(c, FW_STR("ok"));
    seq_suffix(c, seq);
    out_end(c);
}

void report_error(fw_core *c, fw_status status, uint32_t seq)
{
    out_begin(c);
    out_str(c, FW_STR("error:"));
    out_u32(c, (uint32_t)status);
    seq_suffix(c, seq);
    out_char(c, ' ');
    out_nth(c, status_texts, (uint8_t)status);
    out_end(c);
}
