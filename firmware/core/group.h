/* SSC-32 group moves: "#<ch>P<µs>[S<µs/s>]..." then an optional "T<ms>". A group is checked
 * whole before anything changes. */
#ifndef FW_GROUP_H
#define FW_GROUP_H

#include "fw_state.h"
#include "fw_status.h"

/* Executes the group in text (text starts at the first '#'). */
fw_status group_execute(fw_core *c, const char *text);

#endif
