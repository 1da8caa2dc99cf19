"""Memory map and config page of the foot controller board (firmware/BOARD.md)."""
from sf_protocol import NODE_IDS

FLASH_BASE = 0x0800_0000
FLASH_SIZE = 512 * 1024
PAGE_SIZE = 2048
APP_LIMIT = 0x0804_0000          # the application must stay below the update staging area
BOOT_ADDR = 0x0800_0000          # the bootloader (firmware/boot): first 32 KiB of flash
BOOT_BYTES = 32 * 1024
APP_ADDR = 0x0800_8000           # the application slot behind it, up to APP_LIMIT (224 KiB)
# Application image descriptor (firmware/include/foot/image.h), behind the 16 core vectors.
IMAGE_DESC_OFFSET = 0x40
IMAGE_DESC_BYTES = 32
IMAGE_MAGIC = 0x4D49_4653         # "SFIM" in memory order S,F,I,M
IMAGE_BOARD_ID = 0x4734_0001      # STM32G474 sensorized-foot board, revision 1
SRAM_BASE = 0x2000_0000
SRAM_SIZE = 96 * 1024
STAGING_ADDR = 0x0804_0000      # firmware update staging area, up to config page B
CONFIG_ADDR = 0x0807_F800        # config page A (the last flash page)
CONFIG_OFFSET = CONFIG_ADDR - FLASH_BASE
CONFIG_B_ADDR = 0x0807_F000      # config page B (the page before): the other half of the A/B pair
CONFIG_B_OFFSET = CONFIG_B_ADDR - FLASH_BASE
CONFIG_MAGIC = 0x4643_5346       # "FSCF" in memory order F,S,C,F
CONFIG_VERSION = 1
CONFIG_PAYLOAD_BYTES = 180
FLOAT32_MAX = 3.4028234663852886e38  # every calibration value is stored as an IEEE 754 float32
NODES = dict(NODE_IDS)            # foot name -> node ID, the protocol's (leg order)
# Built-in calibration of the firmware (firmware/src/config.c): N and Nm per normalised unit.
NOMINAL_DIAGONAL = (800.0, 800.0, 2000.0, 20.0, 20.0, 20.0)
NOMINAL_CONTACT_ON_N = 40.0
NOMINAL_CONTACT_OFF_N = 20.0
