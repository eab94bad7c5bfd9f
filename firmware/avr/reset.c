#include "reset.h"

#include <avr/io.h>
#include <avr/wdt.h>

/* Saved in .init3, before .bss is cleared, hence .noinit. */
static uint8_t mcusr_at_start __attribute__((section(".noinit")));

/* After a watchdog reset the watchdog stays on at its shortest period: turn it off before
 * anything slow, and clear MCUSR so the next reset reports its own cause. */
static void save_reset_flags(void) __attribute__((naked, used, section(".init3")));
static void save_reset_flags(void)
{
    mcusr_at_start = MCUSR;
    MCUSR = 0;
    wdt_disable();
}

fw_reset_cause reset_cause(void)
{
    if (mcusr_at_start & _BV(PORF))
        return FW_RESET_POWER;
    if (mcusr_at_start & _BV(WDRF))
        return FW_RESET_WATCHDOG;
    if (mcusr_at_start & _BV(BORF))
        return FW_RESET_BROWNOUT;
    if (mcusr_at_start & _BV(EXTRF))
        return FW_RESET_EXTERNAL;
    return FW_RESET_UNKNOWN;
}

void reset_watchdog_start(void)
{
    wdt_enable(WDTO_500MS);
}
