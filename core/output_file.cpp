#include "core/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/error.h"

namespace attache {

namespace fs = std::filesystem;

namespace {

/// Permission bits when the umask cannot be read (/proc missing).
constexpr mode_t kFallbackMode = 0644;
constexpr mode_t kCreateMode = 0666;

/// The process umask, read without changing it (umask(2) would race with other threads).
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "Umask:") {
      std::string octal;
      status >> octal;
      return static_cast<mode_t>(std::stoul(octal, nullptr, 8));
    }
    status.ignore(1 << 20, '\n');
  }
  return static_cast<mode_t>(kCreateMode & ~kFallbackMode);
}

fs::path folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

std::string errno_text() {
  return std::strerror(errno);
}

/// Creates a fresh temporary file next to `path`; returns its descriptor and fills `temp`.
int create_temp_beside(const std::string& path, std::string& temp) {
  const fs::path folder = folder_of(path);
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw OutputError(path, "folder '" + folder.string() + "' does not exist");
  if (fs::is_directory(path, ec)) throw OutputError(path, "is a folder");
  std::string pattern =
      (folder / ("." + fs::path(path).filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  const int fd = ::mkstemp(buffer.data());
  if (fd < 0)
    throw OutputError(path,
                      "cannot create a file in folder '" + folder.string() + "': " + errno_text());
  temp.assign(buffer.data());
  return fd;
}

}  // namespace

void check_output_writable(const std::string& path) {
  std::string temp;
  const int fd = create_temp_beside(path, temp);
  ::close(fd);
  ::unlink(temp.c_str());
}

void write_file_atomically(const std::string& path, const std::string& content) {
  std::string temp;
  const int fd = create_temp_beside(path, temp);
  const auto fail = [&](const std::string& why) {
    ::close(fd);
    ::unlink(temp.c_str());
    throw OutputError(path, why);
  };
  if (::fchmod(fd, kCreateMode & ~current_umask()) != 0)
    fail("cannot set permissions: " + errno_text());
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write failed: " + errno_text());
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    ::unlink(temp.c_str());
    throw OutputError(path, "write failed: " + errno_text());
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = errno_text();
    ::unlink(temp.c_str());
    throw OutputError(path, "cannot rename the finished file into place: " + why);
  }
}

}  // namespace attache
