/* Application image and its descriptor (firmware/BOARD.md "Flash layout").
 *
 * The application is linked at FOOT_APP_ADDR, behind the bootloader. Its first 64 bytes are
 * the 16 Cortex-M core vectors (initial SP, reset handler, ...), the 32 bytes after them the
 * image descriptor, filled in after the link by firmware/boot/stamp_image.py:
 *
 *   offset  type  field
 *   0x00    u32   magic 0x4D49_4653 ("SFIM" in memory order S,F,I,M)
 *   0x04    u16   descriptor layout version, 1
 *   0x06    u16   descriptor bytes, 32
 *   0x08    u32   board / hardware ID (FOOT_IMAGE_BOARD_ID)
 *   0x0C    u32   firmware version, major << 16 | minor << 8 | patch
 *   0x10    u32   image size in bytes, from the first vector to the end of the image
 *   0x14    u32   CRC-32 (IEEE) of the whole image with this field read as zero
 *   0x18    u32   build ID: the first 4 bytes (little-endian) of the SHA-256 of the image with
 *                 the CRC and build-ID fields read as zero
 *   0x1C    u32   reserved, 0
 *
 * An image is bootable only if every check of foot_image_check() passes: the bootloader
 * never jumps into anything else (kocherga's rule), and the application refuses to install
 * a staged image that would fail them. */
#ifndef FOOT_IMAGE_H
#define FOOT_IMAGE_H

#include <stdint.h>

#define FOOT_BOOT_ADDR 0x08000000u
#define FOOT_BOOT_BYTES (32u * 1024u)
#define FOOT_APP_ADDR 0x08008000u          /* VTOR-aligned (128 B at least) */
#define FOOT_APP_SLOT_BYTES (224u * 1024u) /* up to the end of bank 1 */
#define FOOT_SRAM_ADDR 0x20000000u
#define FOOT_SRAM_BYTES (96u * 1024u)

#define FOOT_IMAGE_DESC_OFFSET 0x40u
#define FOOT_IMAGE_DESC_BYTES 32u
#define FOOT_IMAGE_CRC_OFFSET (FOOT_IMAGE_DESC_OFFSET + 0x14u)
#define FOOT_IMAGE_MIN_BYTES (FOOT_IMAGE_DESC_OFFSET + FOOT_IMAGE_DESC_BYTES + 2u)
#define FOOT_IMAGE_MAGIC 0x4D494653u
#define FOOT_IMAGE_DESC_VERSION 1u
#define FOOT_IMAGE_BOARD_ID 0x47340001u /* STM32G474 sensorized-foot board, revision 1 */

typedef struct {
  uint32_t magic;
  uint16_t desc_version;
  uint16_t desc_bytes;
  uint32_t board_id;
  uint32_t version;
  uint32_t image_size;
  uint32_t image_crc32;
  uint32_t build_id;
  uint32_t reserved;
} foot_image_desc;

typedef enum {
  FOOT_IMAGE_OK = 0,
  FOOT_IMAGE_NO_DESCRIPTOR, /* wrong magic or descriptor layout: not an application image */
  FOOT_IMAGE_WRONG_BOARD,   /* built for another board / hardware ID */
  FOOT_IMAGE_BAD_SIZE,      /* descriptor size below the minimum or beyond the slot */
  FOOT_IMAGE_TRUNCATED,     /* fewer bytes present than the descriptor says */
  FOOT_IMAGE_BAD_VECTORS,   /* initial SP not in SRAM or reset vector not Thumb code inside */
  FOOT_IMAGE_BAD_CRC,       /* the bytes do not match the descriptor's CRC-32 */
} foot_image_status;

const char *foot_image_status_name(foot_image_status s);

/* Decodes the descriptor and the two first vectors from the image's first
 * FOOT_IMAGE_DESC_OFFSET + FOOT_IMAGE_DESC_BYTES bytes (little-endian). */
void foot_image_parse(const uint8_t head[FOOT_IMAGE_DESC_OFFSET + FOOT_IMAGE_DESC_BYTES], foot_image_desc *desc,
                      uint32_t *initial_sp, uint32_t *reset_vector);

/* Everything but the CRC: descriptor, board, size against the bytes present and the slot,
 * vectors of an image that runs at run_addr. */
foot_image_status foot_image_check_header(const foot_image_desc *desc, uint32_t initial_sp, uint32_t reset_vector,
                                          uint32_t bytes_present, uint32_t run_addr);

/* CRC-32 state over image bytes [offset, offset + len), the CRC field read as zero.
 * Start with FOOT_CRC32_INIT, finish with foot_crc32_final(). */
uint32_t foot_image_crc_update(uint32_t state, uint32_t offset, const uint8_t *data, uint32_t len);

/* The whole check of the image stored at addr (the slot, or the staging area) that runs at
 * run_addr, reading flash through the HAL; bytes_present bounds what may be read. */
foot_image_status foot_image_check(uint32_t addr, uint32_t bytes_present, uint32_t run_addr, foot_image_desc *desc);

#endif
