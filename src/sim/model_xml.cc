#include "sim/model_xml.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sim/mujoco_handles.h"
#include "sim/temp_files.h"

namespace kubir {

std::string SaveLastModelXml(const mjModel* m) {
  // MuJoCo 2.2.2 saves to a file only: a private temporary one
  std::string name = TempFolder() + "/.kubir_saved_XXXXXX.xml";
  const int fd = mkstemps(name.data(), 4);
  if (fd < 0) throw Error("model.xml: cannot create a temporary file");
  close(fd);
  char err[1024] = "";
  const int ok = mj_saveLastXML(name.c_str(), m, err, sizeof(err));
  std::ifstream in(name);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(name.c_str());
  if (!ok || text.str().empty())
    throw Error(std::string("model.xml: MuJoCo could not save the model: ") +
                (err[0] ? err : "no XML compiled"));
  return text.str();
}

std::string ModelBinary(const mjModel* m) {
  std::string name = TempFolder() + "/.kubir_saved_XXXXXX.mjb";
  const int fd = mkstemps(name.data(), 4);
  if (fd < 0) throw Error("model.mjb: cannot create a temporary file");
  close(fd);
  mj_saveModel(m, name.c_str(), nullptr, 0);
  std::ifstream in(name, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  std::remove(name.c_str());
  if (bytes.str().empty()) throw Error("model.mjb: MuJoCo saved nothing");
  return bytes.str();
}

}  // namespace kubir
