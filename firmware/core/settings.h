/* Persisted settings: defaults, checks, and the EEPROM record (magic, version, little-endian
 * payload, CRC-16 over all of it). A record that fails any check loads factory defaults. */
#ifndef FW_SETTINGS_H
#define FW_SETTINGS_H

#include <stdbool.h>

#include "fw_state.h"

#define FW_PULSE_MIN_US 500u
#define FW_PULSE_MAX_US 2500u

void settings_defaults(fw_settings *s);
bool settings_valid(const fw_settings *s);
/* Whether the record was valid; otherwise s holds the defaults. */
bool settings_load(const fw_hal *hal, fw_settings *s);
/* Whether the record reads back as written. */
bool settings_save(const fw_hal *hal, const fw_settings *s);

#endif
