/* The whole firmware as one translation unit: CMake's avr-gcc build and the Arduino IDE both
 * compile this file, so they build the same sources. The IDE copies the sketch folder with its
 * subfolders, so these relative paths hold there too. */
#include "../core/crc16.c"
#include "../core/dollar.c"
#include "../core/fw_core.c"
#include "../core/group.c"
#include "../core/line.c"
#include "../core/motion.c"
#include "../core/out.c"
#include "../core/report.c"
#include "../core/scan.c"
#include "../core/settings.c"

#include "../avr/clock.c"
#include "../avr/ir.c"
#include "../avr/main.c"
#include "../avr/reset.c"
#include "../avr/servo.c"
#include "../avr/uart.c"
