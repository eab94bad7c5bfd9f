/* The one servo pin map: channel -> BotBoarduino pin (Lynxmotion AL5D wiring). */
#ifndef ARMFW_PINS_H
#define ARMFW_PINS_H

#include <avr/io.h>

typedef struct {
    volatile uint8_t *port;
    volatile uint8_t *ddr;
    uint8_t mask;
} servo_pin;

/* In flash (__flash): the table costs no RAM. */
static const __flash servo_pin servo_pins[] = {
    {&PORTD, &DDRD, _BV(PD2)}, /* 0 base          D2  */
    {&PORTD, &DDRD, _BV(PD3)}, /* 1 shoulder      D3  */
    {&PORTD, &DDRD, _BV(PD4)}, /* 2 elbow         D4  */
    {&PORTB, &DDRB, _BV(PB2)}, /* 3 wrist pitch   D10 */
    {&PORTB, &DDRB, _BV(PB3)}, /* 4 gripper       D11 */
    {&PORTB, &DDRB, _BV(PB4)}, /* 5 wrist rotate  D12 */
};

#endif
