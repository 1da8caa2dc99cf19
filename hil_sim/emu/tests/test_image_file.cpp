// The image file write-back: through a symlink to its target, no temporary file left, and it
// waits for a writer holding the image's lock (a tools/flash run) instead of interleaving.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core.hpp"
#include "image_file.hpp"
#include "sf/emu/foot_mcu.hpp"

namespace fs = std::filesystem;
using sf::emu::kFlashSize;

namespace {
// An image as tools/flash leaves it (the write-back replaces an existing image).
void put_image(const fs::path &path, uint8_t fill) {
  std::ofstream(path, std::ios::binary) << std::string(kFlashSize, static_cast<char>(fill));
}

fs::path scratch_dir() {
  std::string tmpl = (fs::temp_directory_path() / "sf_emu_image.XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return tmpl;
}
}  // namespace

TEST(ImageFile, WritesThroughTheSymlinkAndLeavesNoTemporaryFile) {
  const fs::path dir = scratch_dir();
  const fs::path real = dir / "real.img", link = dir / "links" / "lf.img";
  fs::create_directories(link.parent_path());
  put_image(real, 0x11);
  fs::create_symlink(real, link);
  sf::emu::write_image_file(link.string(), std::vector<uint8_t>(kFlashSize, 0x22));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(sf::emu::read_image_file(real.string())[1234], 0x22);
  int files = 0;
  for (const auto &e : fs::recursive_directory_iterator(dir)) files += e.is_regular_file() && !e.is_symlink() ? 1 : 0;
  EXPECT_EQ(files, 1);  // only real.img
  EXPECT_THROW(sf::emu::write_image_file((dir / "missing" / "x.img").string(), {}), sf::emu::EmuError);
  fs::remove_all(dir);
}

TEST(ImageFile, WaitsForTheLockOfAnotherWriter) {
  const fs::path dir = scratch_dir();
  const fs::path image = dir / "lf.img";
  put_image(image, 0x00);
  const int held = ::open(image.c_str(), O_RDWR);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX), 0);  // what a running tools/flash holds
  std::atomic<bool> written{false};
  std::thread writer([&] {
    sf::emu::write_image_file(image.string(), std::vector<uint8_t>(kFlashSize, 0x33));
    written = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(written.load());  // still waiting
  ::close(held);                 // the other writer is done
  writer.join();
  EXPECT_TRUE(written.load());
  EXPECT_EQ(sf::emu::read_image_file(image.string())[0], 0x33);
  fs::remove_all(dir);
}
