// MuJoCo error and warning handlers for KUBIR-Sim.
//
// MuJoCo's default error handler waits on stdin; its warnings (e.g.
// mjWARN_BADQACC, which silently resets the state inside mj_step) are only
// appended to MUJOCO_LOG.TXT. These handlers make an error a clear message and
// a non-zero exit, and record every warning so that a run can fail loudly.
#ifndef KUBIR_SIM_HANDLERS_H_
#define KUBIR_SIM_HANDLERS_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace kubir {

// Installs the handlers (idempotent). Call at the start of main() and in
// test fixtures.
void InstallMujocoHandlers();

// Warnings recorded since the last ClearMujocoWarnings().
const std::vector<std::string>& MujocoWarnings();
void ClearMujocoWarnings();

// Sum of d->warning[i].number over all warning kinds: MuJoCo counts warnings
// per mjData even when no handler fires.
int WarningCount(const mjData* d);

// Names and counts of the warnings d has raised, e.g. "mjWARN_BADQACC x3".
std::vector<std::string> DescribeWarnings(const mjData* d);

}  // namespace kubir

#endif  // KUBIR_SIM_HANDLERS_H_
