/* What a command comes to: FW_OK, or the code of the "error:<code>" reply. The numbers are the
 * wire protocol's (docs/protocol.md's table is this list), so they never change; the host maps
 * each one by name (server/device/command_error.cpp). Plain C, included by C++ too. */
#ifndef FW_STATUS_H
#define FW_STATUS_H

/* X(name, code, text): the enum and the reply texts come from this one list. */
#define FW_STATUS_LIST(X)                                   \
    X(FW_OK, 0, "ok")                                       \
    X(FW_ERR_CHECKSUM, 1, "bad checksum")                   \
    X(FW_ERR_LINE_TOO_LONG, 2, "line too long")             \
    X(FW_ERR_UNKNOWN_COMMAND, 3, "unknown command")         \
    X(FW_ERR_MALFORMED, 4, "bad number")                    \
    X(FW_ERR_CHANNEL, 5, "bad channel")                     \
    X(FW_ERR_LIMITS, 6, "outside limits")                   \
    X(FW_ERR_BUDGET, 7, "over budget")                      \
    X(FW_ERR_LOCKED, 8, "locked")                           \
    X(FW_ERR_SETTING, 9, "bad setting")                     \
    X(FW_ERR_EEPROM, 10, "eeprom failed")

#define FW_STATUS_ENUM_(name, code, text) name = code,
typedef enum { FW_STATUS_LIST(FW_STATUS_ENUM_) FW_STATUS_COUNT } fw_status;
#undef FW_STATUS_ENUM_

/* The codes of the "ALARM:<code>" lines: macros, so that report.c spells them into its text. */
#define FW_ALARM_ESTOP 1
#define FW_ALARM_HOST_WATCHDOG 2

#endif
