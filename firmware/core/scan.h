/* Scanning decimal numbers out of a NUL-terminated line. */
#ifndef FW_SCAN_H
#define FW_SCAN_H

#include <stdbool.h>
#include <stdint.h>

/* One or more digits, value at most max: stores it, advances *p and returns true. */
bool scan_uint(const char **p, uint32_t max, uint32_t *out);
void scan_spaces(const char **p);

#endif
