#include "sim/mujoco_handles.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "sim/temp_files.h"

namespace kubir {

namespace {

bool FileReadable(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
         access(path.c_str(), R_OK) == 0;
}

// MuJoCo's messages span lines (XML parser errors): fold them into one
std::string OneLine(const char* msg) {
  std::string out;
  bool space = false;
  for (const char* c = msg; *c; ++c) {
    if (*c == '\n' || *c == '\r' || *c == '\t' || *c == ' ') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += *c;
  }
  return out;
}

}  // namespace

ModelPtr LoadModel(const std::string& path) {
  // check first: MuJoCo's message for a missing file is terse
  if (!FileReadable(path)) {
    throw Error("model file '" + path + "': not found or not readable");
  }
  char err[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  if (!m) {
    throw Error("model file '" + path + "': " + OneLine(err));
  }
  return ModelPtr(m);
}

ModelPtr LoadModelFromString(const std::string& xml, const std::string& origin,
                             const std::string& dir) {
  // MuJoCo 2.2.2 loads XML from a file only (the VFS does not resolve
  // includes); write a temporary file beside the includes it needs.
  std::string folder = dir.empty() ? TempFolder() : dir;
  std::string tmpl = folder + "/.kubir_model_XXXXXX.xml";
  std::string name = tmpl;
  int fd = mkstemps(name.data(), 4);
  if (fd < 0) {
    // the model folder may be read-only: fall back to the temporary folder
    // (no includes)
    name = TempFolder() + "/.kubir_model_XXXXXX.xml";
    fd = mkstemps(name.data(), 4);
    if (fd < 0) throw Error(origin + ": cannot create a temporary model file");
  }
  {
    FILE* f = fdopen(fd, "w");
    std::fwrite(xml.data(), 1, xml.size(), f);
    std::fclose(f);
  }
  char err[1024] = "";
  mjModel* m = mj_loadXML(name.c_str(), nullptr, err, sizeof(err));
  std::remove(name.c_str());
  if (!m) throw Error(origin + ": " + OneLine(err));
  return ModelPtr(m);
}

DataPtr MakeData(const mjModel* m) {
  mjData* d = mj_makeData(m);
  if (!d) throw Error("cannot allocate mjData");
  return DataPtr(d);
}

std::string SourceDir() { return KUBIR_SOURCE_DIR; }
std::string DefaultModelPath() { return SourceDir() + "/model/scene.xml"; }
std::string BuiltinPluginDir() { return KUBIR_PLUGIN_DIR; }

}  // namespace kubir
