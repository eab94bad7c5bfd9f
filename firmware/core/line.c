#include "line.h"

#include <stdbool.h>
#include <string.h>

#include "crc16.h"
#include "dollar.h"
#include "group.h"
#include "motion.h"
#include "out.h"
#include "report.h"
#include "scan.h"

static int8_t hex_value(char ch)
{
    if (ch >= '0' && ch <= '9')
        return (int8_t)(ch - '0');
    if (ch >= 'A' && ch <= 'F')
        return (int8_t)(ch - 'A' + 10);
    if (ch >= 'a' && ch <= 'f')
        return (int8_t)(ch - 'a' + 10);
    return -1;
}

/* Strips a "*XXXX" suffix after checking it; true if the line may run. */
static bool checksum_ok(fw_core *c)
{
    char *star = memchr(c->line, '*', c->len);
    if (!star)
        return !c->crc_required;
    uint16_t body = (uint16_t)(star - c->line);
    if (c->len != body + 5u)
        return false;
    uint16_t given = 0;
    for (uint8_t i = 1; i <= 4; i++) {
        int8_t v = hex_value(star[i]);
        if (v < 0)
            return false;
        given = (uint16_t)(given << 4 | (uint16_t)v);
    }
    *star = '\0';
    return given == crc16((const uint8_t *)c->line, body);
}

/* "N<seq> " prefix: advances *p and stores seq; false if the prefix is malformed. */
static bool sequence(const char **p, uint32_t *seq)
{
    *seq = FW_NO_SEQ;
    if (**p != 'N')
        return true;
    (*p)++;
    const char *start = *p;
    if (!scan_uint(p, 65535u, seq) || *p - start > 5 || **p != ' ') {
        *seq = FW_NO_SEQ;
        return false;
    }
    (*p)++;
    return true;
}

static fw_status command(fw_core *c, const char *p, uint32_t now_ms)
{
    if (*p == '#')
        return group_execute(c, p);
    if (*p == '$')
        return dollar_execute(c, p + 1, now_ms);
    if (!strcmp(p, "H")) {
        motion_hold_all(c);
        return FW_OK;
    }
    if (!strcmp(p, "Q")) {
        out_line(c, motion_any_moving(c) ? FW_STR("+") : FW_STR("."));
        return FW_OK;
    }
    if (!strcmp(p, "VER")) {
        out_line(c, FW_STR("ARMFW " FW_VERSION));
        return FW_OK;
    }
    return FW_ERR_UNKNOWN_COMMAND;
}

void line_execute(fw_core *c, uint32_t now_ms)
{
    c->line[c->len] = '\0';
    if (!checksum_ok(c)) {
        report_error(c, FW_ERR_CHECKSUM, FW_NO_SEQ);
        return;
    }
    const char *p = c->line;
    uint32_t seq;
    if (!sequence(&p, &seq)) {
        report_error(c, FW_ERR_MALFORMED, FW_NO_SEQ);
        return;
    }
    fw_status status = command(c, p, now_ms);
    if (status != FW_OK)
        report_error(c, status, seq);
    else
        report_ok(c, seq);
}
