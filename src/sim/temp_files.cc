#include "sim/temp_files.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "sim/error.h"

namespace kubir {

std::string TempFolder() {
  const char* dir = std::getenv("TMPDIR");
  return dir && *dir ? std::string(dir) : std::string("/tmp");
}

TempDir::TempDir(const std::string& prefix, const std::string& what) {
  const std::string folder = TempFolder();
  std::string tmpl = folder + "/" + prefix + "XXXXXX";
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  if (!mkdtemp(name.data()))
    throw Error(what + ": cannot create a temporary folder in '" + folder +
                "' (TMPDIR): " + std::strerror(errno));
  path_ = name.data();
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace kubir
