/* The board: wires the portable core to the timer, UART, ADC, EEPROM and watchdog. */
#include <avr/eeprom.h>
#include <avr/interrupt.h>
#include <avr/wdt.h>

#include "../core/fw_state.h"
#include "clock.h"
#include "ir.h"
#include "reset.h"
#include "servo.h"
#include "uart.h"

static fw_core core;

static void hal_write(void *ctx, const char *data, uint16_t len)
{
    (void)ctx;
    while (len--)
        uart_write((uint8_t)*data++);
}

static void hal_set_pulse(void *ctx, uint8_t ch, uint16_t half_us)
{
    (void)ctx;
    servo_set(ch, half_us);
}

static uint8_t hal_eeprom_read(void *ctx, uint16_t addr)
{
    (void)ctx;
    return eeprom_read_byte((const uint8_t *)addr);
}

/* update, not write: unchanged bytes cost no wear and no 3.4 ms write time. */
static void hal_eeprom_write(void *ctx, uint16_t addr, uint8_t value)
{
    (void)ctx;
    eeprom_update_byte((uint8_t *)addr, value);
}

static uint16_t hal_release_held(void *ctx, uint8_t ch)
{
    (void)ctx;
    return servo_release(ch);
}

static const fw_hal hal = {0, hal_write, hal_set_pulse, hal_eeprom_read, hal_eeprom_write,
                           hal_release_held};

int main(void)
{
    reset_watchdog_start();
    clock_init();
    servo_init();
    uart_init();
    ir_init();
    sei();
    fw_init(&core, &hal, reset_cause(), clock_ms());
    for (;;) {
        wdt_reset();
        if (uart_estop_taken())
            fw_estop(&core);
        int16_t byte = uart_read();
        if (byte >= 0)
            fw_rx(&core, (uint8_t)byte, clock_ms());
        for (uint8_t n = servo_frames_begun(); n; n--)
            fw_frame(&core, clock_ms());
        uint16_t raw;
        uint32_t at_ms;
        if (ir_poll(clock_ms(), &raw, &at_ms))
            fw_ir_sample(&core, raw, at_ms);
    }
}
