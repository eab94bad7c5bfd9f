/* The core's state, private to firmware/core and the board layer (which allocates it
 * statically). Hosts see only the opaque fw_core and fw_core_size(). */
#ifndef FW_STATE_H
#define FW_STATE_H

#include "fw_core.h"

#define FW_LINE_MAX 80u

typedef enum { FW_IDLE = 0, FW_ESTOP, FW_ALARM } fw_lock;

/* Persisted settings; pulses in µs, currents in mA. */
typedef struct {
    uint16_t min_us[FW_CHANNELS];
    uint16_t max_us[FW_CHANNELS];
    uint16_t current_ma[FW_CHANNELS];
    uint16_t budget_ma;
    uint16_t watchdog_ms;
} fw_settings;

/* A channel's ramp, in half-µs: the pulse is start + (target - start) * step / steps. */
typedef struct {
    uint16_t pulse;     /* present pulse; 0 = limp and position unknown */
    uint16_t start;
    uint16_t target;
    uint32_t step;
    uint32_t steps;     /* 0 = not moving */
} fw_channel;

struct fw_core {
    fw_hal hal;
    fw_settings set;
    fw_channel ch[FW_CHANNELS];
    fw_lock lock;
    fw_reset_cause cause;
    char line[FW_LINE_MAX + 1]; /* NUL-terminated once complete */
    uint8_t len;
    uint8_t overflow;       /* the line passed FW_LINE_MAX: discard it whole */
    uint8_t bad_char;       /* a byte outside 0x20..0x7E arrived in the line */
    uint8_t crc_required;   /* $K */
    uint8_t push_ir;        /* $P */
    uint16_t report_ms;     /* $R */
    uint32_t last_report_ms;
    uint32_t last_rx_ms;
    uint16_t out_crc;       /* CRC of the output line being written */
    uint16_t ir_raw;
    uint32_t ir_ms;
};

#endif
