#include "image_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core.hpp"
#include "sf/emu/foot_mcu.hpp"

namespace sf::emu {

namespace {
[[noreturn]] void fail(const std::string &what, const std::string &path) {
  throw EmuError(what + " '" + path + "': " + std::strerror(errno));
}

// Closes a descriptor on every path out.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

bool same_file(int fd, const std::string &path) {
  struct stat a, b;
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// Opens and exclusively locks the file path names now (waiting for a tools/flash to finish);
// retries when another writer renamed a new file into place between the open and the lock.
void lock_target(const std::string &target, Fd &lock) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    lock.fd = ::open(target.c_str(), O_RDWR | O_CLOEXEC);
    if (lock.fd < 0) fail("cannot open target image", target);
    if (::flock(lock.fd, LOCK_EX) != 0) fail("cannot lock target image", target);
    if (same_file(lock.fd, target)) return;
    ::close(lock.fd);
    lock.fd = -1;
  }
  throw EmuError("target image '" + target + "' keeps being replaced by another process");
}

void write_all(int fd, const std::vector<uint8_t> &bytes, const std::string &name) {
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write", name);
    done += static_cast<size_t>(n);
  }
}
}  // namespace

std::vector<uint8_t> read_image_file(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw EmuError("cannot open target image '" + path + "'");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() != kFlashSize) {
    throw EmuError("target image '" + path + "' has " + std::to_string(bytes.size()) +
                   " bytes, expected a 512 KiB flash image (write it with tools/flash)");
  }
  return bytes;
}

void write_image_file(const std::string &path, const std::vector<uint8_t> &bytes) {
  char resolved[PATH_MAX];
  if (::realpath(path.c_str(), resolved) == nullptr) fail("cannot resolve target image", path);
  const std::string target(resolved);  // absolute, symlinks followed
  const size_t slash = target.rfind('/');
  const std::string dir = slash == 0 ? "/" : target.substr(0, slash);
  Fd lock;
  lock_target(target, lock);
  std::string tmpl = dir + "/." + target.substr(slash + 1) + ".XXXXXX.tmp";
  Fd tmp;
  tmp.fd = ::mkstemps(tmpl.data(), 4);
  if (tmp.fd < 0) fail("cannot create a temporary file beside", target);
  try {
    write_all(tmp.fd, bytes, tmpl);
    if (::fsync(tmp.fd) != 0) fail("cannot fsync", tmpl);
    struct stat st;
    if (::fstat(lock.fd, &st) == 0) (void)::fchmod(tmp.fd, st.st_mode & 07777);
    // Locked before it becomes the image: a writer that opens the new file waits for us too.
    if (::flock(tmp.fd, LOCK_EX) != 0) fail("cannot lock", tmpl);
    if (::rename(tmpl.c_str(), target.c_str()) != 0) fail("cannot replace target image", target);
  } catch (...) {
    ::unlink(tmpl.c_str());
    throw;
  }
  Fd folder;
  folder.fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder.fd < 0 || ::fsync(folder.fd) != 0) fail("cannot fsync the directory of", target);
}

}  // namespace sf::emu
