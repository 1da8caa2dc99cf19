// The target's flash image file on disk (tools/flash writes it, the emulator reads it at power
// on and writes the firmware's flash changes back). The write-back follows the same rules as
// tools/flash (tools/sf_flash/image_file.py): through a symlink to the file it names, under an
// exclusive flock on that file (so it never interleaves with a tools/flash run), via a unique
// temporary file in the target's own directory that is fsynced, locked and renamed into place,
// then the directory is fsynced: a crash at any point leaves the old or the new image, whole.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sf::emu {

// The whole 512 KiB image; EmuError if it cannot be read or has another size.
std::vector<uint8_t> read_image_file(const std::string &path);
// Atomically replaces the image (see above); EmuError naming the step that failed.
void write_image_file(const std::string &path, const std::vector<uint8_t> &bytes);

}  // namespace sf::emu
