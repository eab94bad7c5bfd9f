/* One complete host line: checksum, sequence number, command, reply. */
#ifndef FW_LINE_H
#define FW_LINE_H

#include "fw_state.h"

/* c->line holds c->len bytes, all printable; the line is answered exactly once. */
void line_execute(fw_core *c, uint32_t now_ms);

#endif
