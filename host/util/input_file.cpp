#include "util/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "util/errors.hpp"

namespace hexsmooth {
namespace {

class OpenFile {
 public:
  explicit OpenFile(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);  // a FIFO must not block
    if (fd_ < 0) throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
    struct stat st;
    if (::fstat(fd_, &st) != 0) fail("cannot open file");
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
    if (!S_ISREG(st.st_mode))
      throw InputError(path + ": not a regular file (a device, FIFO or socket cannot be read)");
    size_ = static_cast<uint64_t>(st.st_size);
  }
  ~OpenFile() { ::close(fd_); }
  OpenFile(const OpenFile&) = delete;
  OpenFile& operator=(const OpenFile&) = delete;

  uint64_t size() const { return size_; }
  std::string read_all() {
    std::string text(static_cast<size_t>(size_), '\0');
    size_t got = 0;
    while (got < text.size()) {
      const ssize_t n = ::read(fd_, &text[got], text.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) fail("read failed");
      if (n == 0) break;  // the file shrank meanwhile: what is there is what we read
      got += static_cast<size_t>(n);
    }
    text.resize(got);
    return text;
  }

 private:
  [[noreturn]] void fail(const char* what) const {
    throw InputError(path_ + ": " + what + " (" + std::strerror(errno) + ")");
  }
  std::string path_;
  int fd_ = -1;
  uint64_t size_ = 0;
};

}  // namespace

uint64_t check_input_file(const std::string& path) { return OpenFile(path).size(); }

std::string read_input_file(const std::string& path, uint64_t max_bytes) {
  OpenFile f(path);
  if (f.size() > max_bytes)
    throw InputError(path + ": larger than " + std::to_string(max_bytes >> 20) + " MiB (" +
                     std::to_string(f.size()) + " bytes), too large for this kind of file");
  return f.read_all();
}

}  // namespace hexsmooth
