#include "core/file_bytes.h"

#include <fstream>
#include <iterator>

#include "core/error.h"

namespace attache {

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileNotFoundError(path, "cannot open");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw FileNotFoundError(path, "read error");
  return data;
}

}  // namespace attache
