// Temporary files and folders of our own, made in $TMPDIR (POSIX's name for
// the folder of temporary files) when it is set, else in /tmp.
#ifndef KUBIR_SIM_TEMP_FILES_H_
#define KUBIR_SIM_TEMP_FILES_H_

#include <string>

namespace kubir {

// $TMPDIR when set and not empty, else "/tmp"
std::string TempFolder();

// A fresh private folder TempFolder()/<prefix>XXXXXX, removed with all it
// holds when this goes out of scope. Throws kubir::Error naming the folder
// it could not make, for `what` (e.g. "kubir bench").
class TempDir {
 public:
  TempDir(const std::string& prefix, const std::string& what);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace kubir

#endif  // KUBIR_SIM_TEMP_FILES_H_
