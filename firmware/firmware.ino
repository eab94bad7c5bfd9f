// armd board firmware for the Arduino IDE: open this file (the folder is the sketch).
// Board: "Arduino Duemilanove or Diecimila", processor ATmega328P (the BotBoarduino).
// The program is plain C with its own main(): the IDE compiles src/armfw.c, which includes
// core/ and avr/ — the same single translation unit CMake builds — so nothing here is needed.
