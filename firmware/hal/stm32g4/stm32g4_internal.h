/* Functions shared between the files of the stm32g4 port (not part of the HAL). */
#ifndef FOOT_STM32G4_INTERNAL_H
#define FOOT_STM32G4_INTERNAL_H

void foot_stm32g4_spi_init(void);
void foot_stm32g4_crc_init(void);

#endif
