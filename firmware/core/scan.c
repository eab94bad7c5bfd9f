#include "scan.h"

uint8_t scan_uint(const char **p, uint32_t max, uint32_t *out)
{
    const char *s = *p;
    uint32_t v = 0;
    if (*s < '0' || *s > '9')
        return 0;
    while (*s >= '0' && *s <= '9') {
        v = v * 10u + (uint32_t)(*s++ - '0');
        if (v > max)
            return 0;
    }
    *p = s;
    *out = v;
    return 1;
}

void scan_spaces(const char **p)
{
    while (**p == ' ')
        (*p)++;
}
