// Overlays drawn over a rendered frame: ZMP, CoP, support polygon, COM
// projection, contact force arrows, the walk's footstep plan and a corner
// text.
//
// OverlayState holds only plain numbers: the runner fills it from the same
// values it writes to its log, so a live frame and a frame rendered from a
// log replay are identical.
#ifndef KUBIR_RENDER_OVERLAY_H_
#define KUBIR_RENDER_OVERLAY_H_

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "analytic/terrain_surface.h"

namespace kubir::render {

inline constexpr int kMaxSupportVertices = 16;  // convex hull of two soles
inline constexpr int kMaxFootForces = 2;
inline constexpr int kOverlayTextSize = 32;
inline constexpr int kMaxPlannedSteps = 3;  // footsteps of the plan drawn

// a planned footstep: where its sole box will lie (its centre and heading)
struct PlannedFoot {
  double x = 0, y = 0, yaw = 0;  // [m], [rad]
  bool left = true;
};

// Values shown by the overlays; a non-finite zmp / cop hides that marker.
// Fixed-size: filling it allocates nothing.
struct OverlayState {
  double zmp[2] = {NAN, NAN};       // model ZMP on the ground [m]
  double cop[2] = {NAN, NAN};       // contact centre of pressure [m]
  double com[3] = {NAN, NAN, NAN};  // whole-body COM [m]
  // instantaneous capture point on the ground (kubir view fills it; NaN:
  // not drawn, as in the videos) [m]
  double capture[2] = {NAN, NAN};

  int support_count = 0;  // support polygon, counter-clockwise, ground plane
  double support[kMaxSupportVertices][2] = {};

  int force_count = 0;  // contact force per foot: application point, force
  double force_point[kMaxFootForces][3] = {};  // [m]
  double force[kMaxFootForces][3] = {};        // [N]

  // the walk's next footsteps (the next one first) and the sole's half
  // length and width they are drawn with
  int step_count = 0;
  PlannedFoot steps[kMaxPlannedSteps];
  double sole_half[2] = {0, 0};  // [m]

  double time = 0;                          // simulation time [s]
  char phase[kOverlayTextSize] = "";        // gait phase, e.g. "double support"
  double worst_ratio = NAN;                 // max |tau| / rated over joints
  char worst_joint[kOverlayTextSize] = "";  // joint with that ratio

  // Copy helpers (truncate; no allocation).
  void SetPhase(const char* s);
  void SetWorstJoint(const char* s);
  // Sets the support polygon; keeps the first kMaxSupportVertices points.
  void SetSupport(const double (*xy)[2], int n);
  // Adds one foot force; ignored beyond kMaxFootForces.
  void AddFootForce(const double point[3], const double f[3]);
  void ClearForces() { force_count = 0; }
  // Adds one planned footstep; ignored beyond kMaxPlannedSteps.
  void AddPlannedStep(const PlannedFoot& f);
};

// Which overlays to draw; all on by default.
struct OverlayFlags {
  bool zmp = true;
  bool cop = true;
  bool support_polygon = true;
  bool com = true;
  bool forces = true;
  bool text = true;
  bool capture = true;    // drawn when OverlayState::capture is finite
  bool footsteps = true;  // the walk's footstep plan (OverlayState::steps)

  static OverlayFlags None() {
    return {false, false, false, false, false, false, false, false};
  }
};

// Drawing parameters shared by live and replay rendering.
struct OverlayStyle {
  double ground_z = 0;  // ground plane height [m]
  // terrain boxes (sim/terrain_geoms.h): when there are any, the ground
  // markers lie on the terrain under them instead of on ground_z
  std::vector<TerrainBox> terrain;
  double force_scale = 0.001;    // arrow length per newton [m/N]
  double marker_radius = 0.025;  // ZMP / CoP / COM disc radius [m]
  double line_radius = 0.004;    // support polygon capsule radius [m]
  double arrow_width = 0.012;    // force arrow shaft width [m]
  float zmp_rgba[4] = {0.95f, 0.10f, 0.10f, 1.0f};    // red
  float cop_rgba[4] = {0.10f, 0.85f, 0.15f, 1.0f};    // green
  float com_rgba[4] = {0.15f, 0.35f, 1.00f, 1.0f};    // blue
  float support_rgba[4] = {1.0f, 0.85f, 0.0f, 1.0f};  // yellow
  float force_rgba[4] = {1.0f, 0.45f, 0.0f, 1.0f};    // orange
  float capture_rgba[4] = {0.75f, 0.2f, 0.9f, 1.0f};  // purple
  // planned footsteps: left, right; the later ones dimmed by step_dim
  float step_left_rgba[4] = {0.0f, 0.9f, 0.9f, 1.0f};    // cyan
  float step_right_rgba[4] = {1.0f, 0.3f, 0.75f, 1.0f};  // pink
  float step_dim = 0.5f;
};

// Number of scene geoms the overlays may add at most (size mjvScene with it).
int MaxOverlayGeoms();

// Appends the overlay geoms to scn after mjv_updateScene. Stops when
// scn->maxgeom is reached; returns the number of geoms that did not fit.
int AddOverlayGeoms(const OverlayState& s, const OverlayFlags& flags,
                    const OverlayStyle& style, mjvScene* scn);

// Corner text: labels (left column) and values (right column), each line
// separated by '\n'; written into fixed buffers of size n.
void FormatOverlayText(const OverlayState& s, char* labels, char* values,
                       size_t n);

}  // namespace kubir::render

#endif  // KUBIR_RENDER_OVERLAY_H_
