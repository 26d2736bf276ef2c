// kubir::Error, the user-facing error: one clear message naming the file,
// field and value. Its own header (no MuJoCo), so that the areas that only
// report errors (log, report, sweep, the controllers' params.h) include
// nothing else of sim.
#ifndef KUBIR_SIM_ERROR_H_
#define KUBIR_SIM_ERROR_H_

#include <stdexcept>

namespace kubir {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kubir

#endif  // KUBIR_SIM_ERROR_H_
