/* SSC-32 group moves: "#<ch>P<µs>[S<µs/s>]..." then an optional "T<ms>". A group is checked
 * whole before anything changes. */
#ifndef FW_GROUP_H
#define FW_GROUP_H

#include "fw_state.h"

/* Executes the group in text (just after nothing: text starts at the first '#').
 * Returns 0 or the protocol error code. */
uint8_t group_execute(fw_core *c, const char *text);

#endif
