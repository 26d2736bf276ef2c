// MJCF of the roll-load chain (see roll_load_rig.h)
#include "compare/roll_load_rig.h"

#include <sstream>

namespace kubir {

std::string RollLoadRigXml(const roll_load::Chain& c) {
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model='roll_load'><option gravity='0 0 " << -c.g
    << "'/><worldbody>";
  x << "<body name='l0' pos='0 0 " << c.ankle_height << "'>";
  for (int i = 0; i < 4; ++i) {
    const roll_load::Link& l = c.link[i];
    const double dir = l.hangs ? -1 : 1;
    if (i > 0) {
      const roll_load::Link& p = c.link[i - 1];
      x << "<body name='l" << i << "' pos='0 " << p.lateral << " "
        << (p.hangs ? -1 : 1) * p.length << "'>";
    }
    x << "<joint name='theta" << i + 1 << "' type='hinge' axis='1 0 0'/>"
      << "<inertial pos='0 0 " << dir * l.lever << "' mass='" << l.mass
      << "' diaginertia='0.01 0.01 0.01'/>";
  }
  x << "</body></body></body></body></worldbody><actuator>";
  for (int i = 0; i < 4; ++i) {
    x << "<motor joint='theta" << i + 1 << "' gear='1'/>";
  }
  x << "</actuator></mujoco>";
  return x.str();
}

}  // namespace kubir
