/* The firmware's portable core: line parser, command execution, ramps, limits and the host
 * watchdog. No AVR headers here: the same code runs on the board (firmware/avr), in host unit
 * tests and inside the simulator (sim/), so the protocol in docs/protocol.md has one
 * implementation. The board layer owns time and hardware; it calls in, the core calls out. */
#ifndef FW_CORE_H
#define FW_CORE_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FW_CHANNELS 6
#define FW_FRAME_MS 20u
#define FW_EEPROM_BYTES 64u

typedef enum {
    FW_RESET_POWER = 0,
    FW_RESET_EXTERNAL,
    FW_RESET_BROWNOUT,
    FW_RESET_WATCHDOG,
    FW_RESET_UNKNOWN
} fw_reset_cause;

/* What the core needs from the board. Every call is short. */
typedef struct {
    void *ctx;
    /* Queue bytes for the UART; the board may wait for room while its TX buffer drains. */
    void (*write)(void *ctx, const char *data, uint16_t len);
    /* Set a channel's pulse width in half-microseconds from the next frame on; 0 = no pulse. */
    void (*set_pulse)(void *ctx, uint8_t ch, uint16_t half_us);
    /* The core's settings record uses EEPROM bytes 0..FW_EEPROM_BYTES-1. */
    uint8_t (*eeprom_read)(void *ctx, uint16_t addr);
    void (*eeprom_write)(void *ctx, uint16_t addr, uint8_t value);
    /* From fw_rt_estop on, the board holds every output at the pulse it carries (set_pulse
     * changes nothing); fw_estop reads each channel's held pulse through this, in half-µs
     * (0 = none), which hands the channel back to set_pulse. */
    uint16_t (*release_held)(void *ctx, uint8_t ch);
} fw_hal;

typedef struct fw_core fw_core;

/* Storage is the caller's: hosts allocate fw_core_size() bytes (aligned as malloc does), the
 * board a static instance from fw_state.h. The core has no globals: run as many as you like.
 * The hal struct is copied, so it need not outlive fw_init. */
uint16_t fw_core_size(void);
void fw_init(fw_core *core, const fw_hal *hal, fw_reset_cause cause, uint32_t now_ms);
/* One received byte, in arrival order. The status and cancel bytes act at once; the emergency
 * stop is the board's (fw_rt_estop), here a '!' only spoils the line it falls into. */
void fw_rx(fw_core *core, uint8_t byte, uint32_t now_ms);
/* For the board's receive interrupt: every byte as it arrives, before it waits in a buffer (and
 * when the buffer is full), so a stop never queues behind a busy main loop. True when the byte
 * completes "!!" (two in a row: one byte damaged into a '!' must not stop the arm): the board
 * then holds its outputs at once and calls fw_estop as soon as it can. *previous is the byte
 * before, kept by the caller; nothing else touches it, so this needs no lock. */
bool fw_rt_estop(uint8_t *previous, uint8_t byte);
/* The emergency stop: every channel stays at the pulse the board holds, state Estop until $X,
 * "ALARM:1". */
void fw_estop(fw_core *core);
/* Once per 20 ms servo frame: advance ramps, check the host watchdog, emit due reports. */
void fw_frame(fw_core *core, uint32_t now_ms);
/* A new 10-bit sample of the IR sensor taken at now_ms. */
void fw_ir_sample(fw_core *core, uint16_t raw, uint32_t now_ms);

#ifdef __cplusplus
}
#endif

#endif
