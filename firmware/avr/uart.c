#include "uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#include "../core/fw_core.h"
#include "servo.h"

#define BAUD 115200ul
/* Power-of-two sizes so the indices wrap with a mask. TX holds a full status line. */
#define RX_SIZE 64u
#define TX_SIZE 128u

static volatile uint8_t rx_buf[RX_SIZE];
static volatile uint8_t rx_head, rx_tail;
static volatile uint8_t tx_buf[TX_SIZE];
static volatile uint8_t tx_head, tx_tail;
static uint8_t rx_previous; /* only the RX interrupt touches it */
static volatile bool estop_seen;

void uart_init(void)
{
    /* U2X: 16 MHz / 8 / (16 + 1) = 117647 baud, 2.1 % fast, as every Arduino does it. */
    UCSR0A = _BV(U2X0);
    UBRR0 = F_CPU / 8u / BAUD - 1u;
    UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
    UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

int16_t uart_read(void)
{
    if (rx_head == rx_tail)
        return -1;
    uint8_t byte = rx_buf[rx_tail];
    rx_tail = (rx_tail + 1u) & (RX_SIZE - 1u);
    return byte;
}

void uart_write(uint8_t byte)
{
    uint8_t next = (tx_head + 1u) & (TX_SIZE - 1u);
    while (next == tx_tail) {
    }
    tx_buf[tx_head] = byte;
    tx_head = next;
    UCSR0B |= _BV(UDRIE0);
}

bool uart_estop_taken(void)
{
    bool seen;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        seen = estop_seen;
        estop_seen = false;
    }
    return seen;
}

/* The stop acts here, before the ring: behind however many bytes wait there, whatever the main
 * loop is busy with, and when the ring is full. A byte that finds the ring full is dropped: the
 * line it belonged to will fail its checks. */
ISR(USART_RX_vect)
{
    uint8_t byte = UDR0;
    if (fw_rt_estop(&rx_previous, byte)) {
        servo_hold_all();
        estop_seen = true;
    }
    uint8_t next = (rx_head + 1u) & (RX_SIZE - 1u);
    if (next != rx_tail) {
        rx_buf[rx_head] = byte;
        rx_head = next;
    }
}

ISR(USART_UDRE_vect)
{
    UDR0 = tx_buf[tx_tail];
    tx_tail = (tx_tail + 1u) & (TX_SIZE - 1u);
    if (tx_tail == tx_head)
        UCSR0B &= (uint8_t)~_BV(UDRIE0);
}
