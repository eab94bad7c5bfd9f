#include "out.h"

#include "crc16.h"

void out_begin(fw_core *c)
{
    c->out_crc = CRC16_INIT;
}

void out_char(fw_core *c, char ch)
{
    c->out_crc = crc16_update(c->out_crc, (uint8_t)ch);
    c->hal.write(c->hal.ctx, &ch, 1);
}

void out_str(fw_core *c, const FW_ROM char *s)
{
    while (*s)
        out_char(c, *s++);
}

void out_nth(fw_core *c, const FW_ROM char *list, uint8_t n)
{
    while (n--)
        while (*list++)
            ;
    out_str(c, list);
}

void out_u32(fw_core *c, uint32_t v)
{
    char digits[10];
    uint8_t n = 0;
    do {
        digits[n++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v);
    while (n)
        out_char(c, digits[--n]);
}

void out_end(fw_core *c)
{
    static const FW_ROM char hex[] = "0123456789ABCDEF";
    char tail[8] = {'*', 0, 0, 0, 0, '\r', '\n', 0};
    for (uint8_t i = 0; i < 4; i++)
        tail[1 + i] = hex[(c->out_crc >> (12 - 4 * i)) & 0xFu];
    c->hal.write(c->hal.ctx, tail, 7);
}

void out_line(fw_core *c, const FW_ROM char *s)
{
    out_begin(c);
    out_str(c, s);
    out_end(c);
}
