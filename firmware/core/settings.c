#include "settings.h"

#include "crc16.h"
#include "rom.h"

#define RECORD_MAGIC 0xA5u
#define RECORD_VERSION 1u
#define RECORD_WORDS (3u * FW_CHANNELS + 2u)
/* magic, version, payload, CRC */
#define RECORD_BYTES (2u + 2u * RECORD_WORDS + 2u)

_Static_assert(RECORD_BYTES <= FW_EEPROM_BYTES, "settings record outgrew its EEPROM area");

/* The paper's servo currents while moving, in channel order (SSC-32 AL5D wiring). */
static const FW_ROM uint16_t default_current_ma[FW_CHANNELS] = {180, 830, 285, 450, 180, 340};

void settings_defaults(fw_settings *s)
{
    for (uint8_t i = 0; i < FW_CHANNELS; i++) {
        s->min_us[i] = FW_PULSE_MIN_US;
        s->max_us[i] = FW_PULSE_MAX_US;
        s->current_ma[i] = default_current_ma[i];
    }
    s->budget_ma = 2250;
    s->watchdog_ms = 1000;
}

bool settings_valid(const fw_settings *s)
{
    for (uint8_t i = 0; i < FW_CHANNELS; i++) {
        if (s->min_us[i] < FW_PULSE_MIN_US || s->max_us[i] > FW_PULSE_MAX_US ||
            s->min_us[i] >= s->max_us[i] || s->current_ma[i] > 5000u)
            return false;
    }
    if (s->budget_ma > 20000u)
        return false;
    return s->watchdog_ms == 0 || (s->watchdog_ms >= 100u && s->watchdog_ms <= 60000u);
}

/* The record's words in a fixed order, so the layout does not depend on struct padding. */
static uint16_t *word_at(fw_settings *s, uint8_t i)
{
    if (i < FW_CHANNELS)
        return &s->min_us[i];
    if (i < 2 * FW_CHANNELS)
        return &s->max_us[i - FW_CHANNELS];
    if (i < 3 * FW_CHANNELS)
        return &s->current_ma[i - 2 * FW_CHANNELS];
    return i == 3 * FW_CHANNELS ? &s->budget_ma : &s->watchdog_ms;
}

static void encode(const fw_settings *s, uint8_t rec[RECORD_BYTES])
{
    fw_settings copy = *s;
    rec[0] = RECORD_MAGIC;
    rec[1] = RECORD_VERSION;
    for (uint8_t i = 0; i < RECORD_WORDS; i++) {
        uint16_t w = *word_at(&copy, i);
        rec[2 + 2 * i] = (uint8_t)w;
        rec[3 + 2 * i] = (uint8_t)(w >> 8);
    }
    uint16_t crc = crc16(rec, RECORD_BYTES - 2);
    rec[RECORD_BYTES - 2] = (uint8_t)crc;
    rec[RECORD_BYTES - 1] = (uint8_t)(crc >> 8);
}

static bool decode(const uint8_t rec[RECORD_BYTES], fw_settings *s)
{
    uint16_t crc = (uint16_t)(rec[RECORD_BYTES - 2] | (rec[RECORD_BYTES - 1] << 8));
    if (rec[0] != RECORD_MAGIC || rec[1] != RECORD_VERSION || crc != crc16(rec, RECORD_BYTES - 2))
        return false;
    for (uint8_t i = 0; i < RECORD_WORDS; i++)
        *word_at(s, i) = (uint16_t)(rec[2 + 2 * i] | (rec[3 + 2 * i] << 8));
    return settings_valid(s);
}

bool settings_load(const fw_hal *hal, fw_settings *s)
{
    uint8_t rec[RECORD_BYTES];
    for (uint8_t i = 0; i < RECORD_BYTES; i++)
        rec[i] = hal->eeprom_read(hal->ctx, i);
    if (decode(rec, s))
        return true;
    settings_defaults(s);
    return false;
}

bool settings_save(const fw_hal *hal, const fw_settings *s)
{
    uint8_t rec[RECORD_BYTES];
    encode(s, rec);
    bool same = true;
    for (uint8_t i = 0; i < RECORD_BYTES; i++) {
        hal->eeprom_write(hal->ctx, i, rec[i]);
        same &= hal->eeprom_read(hal->ctx, i) == rec[i];
    }
    return same;
}
