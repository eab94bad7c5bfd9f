/* Output lines: every line the firmware writes ends with "*CRC\r\n", the CRC covering the bytes
 * before '*'. Lines are written in pieces, so no output buffer is needed. */
#ifndef FW_OUT_H
#define FW_OUT_H

#include "fw_state.h"
#include "rom.h"

void out_begin(fw_core *c);
void out_char(fw_core *c, char ch);
void out_str(fw_core *c, const FW_ROM char *s);
/* The n-th of the NUL-separated strings in list. */
void out_nth(fw_core *c, const FW_ROM char *list, uint8_t n);
void out_u32(fw_core *c, uint32_t v);
void out_end(fw_core *c);

/* A whole line: s then the CRC. */
void out_line(fw_core *c, const FW_ROM char *s);

#endif
