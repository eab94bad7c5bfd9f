/* Reset cause and the hardware watchdog. */
#ifndef ARMFW_RESET_H
#define ARMFW_RESET_H

#include "../core/fw_core.h"

#define ARMFW_WDT_MS 500u

fw_reset_cause reset_cause(void);
void reset_watchdog_start(void);

#endif
