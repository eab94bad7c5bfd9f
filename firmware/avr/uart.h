/* USART0 at 115200 8N1 with interrupt-driven RX and TX ring buffers. */
#ifndef ARMFW_UART_H
#define ARMFW_UART_H

#include <stdbool.h>
#include <stdint.h>

void uart_init(void);
/* The next received byte, or -1. */
int16_t uart_read(void);
/* Waits while the TX ring is full. */
void uart_write(uint8_t byte);
/* Whether the receive interrupt saw "!!" (and held the servos) since the last call. */
bool uart_estop_taken(void);

#endif
