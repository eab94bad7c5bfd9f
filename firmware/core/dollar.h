/* The "$" commands: settings, clear, factory reset, banner. */
#ifndef FW_DOLLAR_H
#define FW_DOLLAR_H

#include "fw_state.h"

/* text points just past the '$'. Returns 0 or the protocol error code. */
uint8_t dollar_execute(fw_core *c, const char *text, uint32_t now_ms);

#endif
