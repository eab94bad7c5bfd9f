/* Lines the firmware sends unasked or on query: banner, status, IR samples, alarms, replies. */
#ifndef FW_REPORT_H
#define FW_REPORT_H

#include "fw_state.h"
#include "fw_status.h"

#define FW_VERSION "1.0.0"
#define FW_PROTOCOL 1

/* No sequence number to echo. */
#define FW_NO_SEQ 0xFFFFFFFFu

void report_banner(fw_core *c);
void report_status(fw_core *c, uint32_t now_ms);
void report_ir(fw_core *c);
void report_alarm(fw_core *c, fw_lock lock);
void report_ok(fw_core *c, uint32_t seq);
void report_error(fw_core *c, fw_status status, uint32_t seq);

#endif
