/* Constant text in flash on the board: avr-gcc would otherwise copy every string literal into
 * the 2 KB of RAM. On hosts the macros vanish and this is plain C11. */
#ifndef FW_ROM_H
#define FW_ROM_H

#ifdef __AVR__
#define FW_ROM __flash
#define FW_STR(s) (__extension__({ static const __flash char rom_str_[] = (s); &rom_str_[0]; }))
#else
#define FW_ROM
#define FW_STR(s) (s)
#endif

#endif
