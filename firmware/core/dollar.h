/* The "$" commands: settings, clear, factory reset, banner. */
#ifndef FW_DOLLAR_H
#define FW_DOLLAR_H

#include "fw_state.h"
#include "fw_status.h"

/* text points just past the '$'. */
fw_status dollar_execute(fw_core *c, const char *text, uint32_t now_ms);

#endif
