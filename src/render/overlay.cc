#include "render/overlay.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace kubir::render {

namespace {

// discs are stacked (COM below ZMP below CoP) with shrinking radii so that
// coinciding markers show as concentric rings
constexpr double kDiscHalfHeight = 0.001;  // [m]
constexpr double kComDiscLift = 0.001;     // disc centre above ground [m]
constexpr double kZmpDiscLift = 0.002;
constexpr double kCopDiscLift = 0.003;
constexpr double kSupportLift = 0.004;
constexpr double kCaptureLift = 0.0025;
constexpr double kStepLift = 0.005;  // planned footstep outlines
constexpr double kComRadius = 1.0;   // fractions of marker_radius
constexpr double kZmpRadius = 0.7;
constexpr double kCopRadius = 0.4;
constexpr double kCaptureRadius = 0.55;
constexpr double kComBallRadius = 0.6;
constexpr double kMinArrowLength = 1e-4;  // shorter arrows are not drawn [m]

constexpr int kMarkerGeoms = 4;    // COM, ZMP, CoP, capture point discs
constexpr int kComExtraGeoms = 2;  // ball at the COM, drop line
constexpr int kStepEdges = 4;      // a footstep's outline: one per edge

void CopyText(char* dst, const char* src) {
  std::snprintf(dst, kOverlayTextSize, "%s", src ? src : "");
}

// next free geom or nullptr when the scene is full
mjvGeom* NextGeom(mjvScene* scn, int* dropped) {
  if (scn->ngeom >= scn->maxgeom) {
    ++*dropped;
    return nullptr;
  }
  mjvGeom* g = scn->geoms + scn->ngeom++;
  return g;
}

void InitDecor(mjvGeom* g, int type, const mjtNum size[3], const mjtNum pos[3],
               const float rgba[4]) {
  mjv_initGeom(g, type, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->emission = 0.3f;  // stay visible in shade
}

void AddDisc(mjvScene* scn, int* dropped, double x, double y, double z,
             double radius, const float rgba[4]) {
  mjvGeom* g = NextGeom(scn, dropped);
  if (!g) return;
  const mjtNum size[3] = {radius, radius, kDiscHalfHeight};
  const mjtNum pos[3] = {x, y, z};
  InitDecor(g, mjGEOM_CYLINDER, size, pos, rgba);
}

void AddConnector(mjvScene* scn, int* dropped, int type, double width,
                  const double a[3], const double b[3], const float rgba[4]) {
  mjvGeom* g = NextGeom(scn, dropped);
  if (!g) return;
  InitDecor(g, type, nullptr, nullptr, rgba);
  mjv_makeConnector(g, type, width, a[0], a[1], a[2], b[0], b[1], b[2]);
}

bool Finite2(const double p[2]) {
  return std::isfinite(p[0]) && std::isfinite(p[1]);
}

}  // namespace

void OverlayState::SetPhase(const char* s) { CopyText(phase, s); }
void OverlayState::SetWorstJoint(const char* s) { CopyText(worst_joint, s); }

void OverlayState::SetSupport(const double (*xy)[2], int n) {
  support_count =
      n < 0 ? 0 : (n > kMaxSupportVertices ? kMaxSupportVertices : n);
  for (int i = 0; i < support_count; ++i) {
    support[i][0] = xy[i][0];
    support[i][1] = xy[i][1];
  }
}

void OverlayState::AddFootForce(const double point[3], const double f[3]) {
  if (force_count >= kMaxFootForces) return;
  for (int k = 0; k < 3; ++k) {
    force_point[force_count][k] = point[k];
    force[force_count][k] = f[k];
  }
  ++force_count;
}

void OverlayState::AddPlannedStep(const PlannedFoot& f) {
  if (step_count >= kMaxPlannedSteps) return;
  steps[step_count++] = f;
}

int MaxOverlayGeoms() {
  return kMarkerGeoms + kComExtraGeoms + kMaxSupportVertices + kMaxFootForces +
         kStepEdges * kMaxPlannedSteps;
}

int AddOverlayGeoms(const OverlayState& s, const OverlayFlags& flags,
                    const OverlayStyle& style, mjvScene* scn) {
  int dropped = 0;
  const double r = style.marker_radius;
  // the ground under (x, y): the terrain's top there, else the plane
  const auto ground = [&style](double x, double y) {
    return style.terrain.empty() ? style.ground_z
                                 : SurfaceAt(style.terrain, x, y).height;
  };

  // COM: ball at the COM, a drop line and a disc at its ground projection
  if (flags.com && std::isfinite(s.com[0]) && std::isfinite(s.com[1]) &&
      std::isfinite(s.com[2])) {
    mjvGeom* g = NextGeom(scn, &dropped);
    if (g) {
      const mjtNum size[3] = {kComBallRadius * r, 0, 0};
      InitDecor(g, mjGEOM_SPHERE, size, s.com, style.com_rgba);
    }
    const double foot[3] = {s.com[0], s.com[1], ground(s.com[0], s.com[1])};
    AddConnector(scn, &dropped, mjGEOM_CAPSULE, 0.5 * style.line_radius, s.com,
                 foot, style.com_rgba);
    AddDisc(scn, &dropped, s.com[0], s.com[1], foot[2] + kComDiscLift,
            kComRadius * r, style.com_rgba);
  }

  // model ZMP and contact CoP: discs on the ground, CoP on top
  if (flags.zmp && Finite2(s.zmp)) {
    AddDisc(scn, &dropped, s.zmp[0], s.zmp[1],
            ground(s.zmp[0], s.zmp[1]) + kZmpDiscLift, kZmpRadius * r,
            style.zmp_rgba);
  }
  if (flags.cop && Finite2(s.cop)) {
    AddDisc(scn, &dropped, s.cop[0], s.cop[1],
            ground(s.cop[0], s.cop[1]) + kCopDiscLift, kCopRadius * r,
            style.cop_rgba);
  }

  if (flags.capture && Finite2(s.capture)) {
    AddDisc(scn, &dropped, s.capture[0], s.capture[1],
            ground(s.capture[0], s.capture[1]) + kCaptureLift,
            kCaptureRadius * r, style.capture_rgba);
  }

  // support polygon outline: one capsule per edge, closed
  if (flags.support_polygon && s.support_count >= 2) {
    const int n = s.support_count;
    const int edges = n == 2 ? 1 : n;
    for (int i = 0; i < edges; ++i) {
      const double* p = s.support[i];
      const double* q = s.support[(i + 1) % n];
      const double a[3] = {p[0], p[1], ground(p[0], p[1]) + kSupportLift};
      const double b[3] = {q[0], q[1], ground(q[0], q[1]) + kSupportLift};
      AddConnector(scn, &dropped, mjGEOM_CAPSULE, style.line_radius, a, b,
                   style.support_rgba);
    }
  }

  // planned footsteps: the sole's outline at each, on the ground under its
  // corners; the next one bright, the later ones dimmed
  if (flags.footsteps && s.sole_half[0] > 0 && s.sole_half[1] > 0) {
    for (int i = 0; i < s.step_count && i < kMaxPlannedSteps; ++i) {
      const PlannedFoot& f = s.steps[i];
      if (!std::isfinite(f.x + f.y + f.yaw)) continue;
      const float* base = f.left ? style.step_left_rgba : style.step_right_rgba;
      const float dim = i == 0 ? 1.0f : style.step_dim;
      const float rgba[4] = {dim * base[0], dim * base[1], dim * base[2],
                             base[3]};
      const double c = std::cos(f.yaw), sn = std::sin(f.yaw);
      const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
      double corner[4][3];
      for (int k = 0; k < 4; ++k) {
        const double lx = sx[k] * s.sole_half[0], ly = sy[k] * s.sole_half[1];
        corner[k][0] = f.x + c * lx - sn * ly;
        corner[k][1] = f.y + sn * lx + c * ly;
        corner[k][2] = ground(corner[k][0], corner[k][1]) + kStepLift;
      }
      for (int k = 0; k < kStepEdges; ++k) {
        AddConnector(scn, &dropped, mjGEOM_CAPSULE, style.line_radius,
                     corner[k], corner[(k + 1) % 4], rgba);
      }
    }
  }

  // contact force arrows from the application point along the force
  if (flags.forces) {
    for (int i = 0; i < s.force_count && i < kMaxFootForces; ++i) {
      const double* p = s.force_point[i];
      const double* f = s.force[i];
      const double b[3] = {p[0] + style.force_scale * f[0],
                           p[1] + style.force_scale * f[1],
                           p[2] + style.force_scale * f[2]};
      const double len = std::sqrt((b[0] - p[0]) * (b[0] - p[0]) +
                                   (b[1] - p[1]) * (b[1] - p[1]) +
                                   (b[2] - p[2]) * (b[2] - p[2]));
      if (!(len >= kMinArrowLength)) continue;  // also skips NaN
      AddConnector(scn, &dropped, mjGEOM_ARROW, style.arrow_width, p, b,
                   style.force_rgba);
    }
  }
  return dropped;
}

void FormatOverlayText(const OverlayState& s, char* labels, char* values,
                       size_t n) {
  std::snprintf(labels, n, "time\nphase\nworst torque");
  char ratio[64];
  if (std::isfinite(s.worst_ratio)) {
    std::snprintf(ratio, sizeof(ratio), "%.0f %% rated (%s)",
                  100.0 * s.worst_ratio, s.worst_joint);
  } else {
    std::snprintf(ratio, sizeof(ratio), "-");
  }
  std::snprintf(values, n, "%.3f s\n%s\n%s", s.time, s.phase[0] ? s.phase : "-",
                ratio);
}

}  // namespace kubir::render
