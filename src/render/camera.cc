#include "render/camera.h"

#include <cmath>
#include <cstdio>

#include "sim/mujoco_handles.h"

namespace kubir::render {

namespace {

constexpr double kSideAzimuth = 270;   // camera on +y, looking along -y
constexpr double kFrontAzimuth = 180;  // camera on +x, looking along -x
constexpr double kFixedElevation = -10;
// the option's default track camera: front-left of the robot, slightly
// above, far enough to keep the whole 1.3 m robot (head to soles) in a 16:9
// frame (the library's default distance crops KUBIR's feet)
constexpr double kTrackAzimuth = 225;    // [deg]
constexpr double kTrackElevation = -12;  // [deg]
constexpr double kTrackDistance = 3.4;   // [m]

// position of body b at qpos0 (where a fixed camera aims by default)
void BodyPosAtQpos0(const mjModel* m, int b, mjtNum out[3]) {
  DataPtr d = MakeData(m);
  mj_kinematics(m, d.get());
  mju_copy3(out, d->xpos + 3 * b);
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) s += ", ";
    s += names[i];
  }
  return s;
}

}  // namespace

CameraSpec CameraSpec::Track(double azimuth, double elevation,
                             double distance) {
  CameraSpec c;
  c.kind = Kind::kTrack;
  c.azimuth = azimuth;
  c.elevation = elevation;
  c.distance = distance;
  return c;
}

CameraSpec CameraSpec::Side(double distance) {
  CameraSpec c;
  c.kind = Kind::kSide;
  c.azimuth = kSideAzimuth;
  c.elevation = kFixedElevation;
  c.distance = distance;
  return c;
}

CameraSpec CameraSpec::Front(double distance) {
  CameraSpec c;
  c.kind = Kind::kFront;
  c.azimuth = kFrontAzimuth;
  c.elevation = kFixedElevation;
  c.distance = distance;
  return c;
}

CameraSpec CameraSpec::Free(double azimuth, double elevation, double distance,
                            const double lookat[3]) {
  CameraSpec c;
  c.kind = Kind::kFree;
  c.azimuth = azimuth;
  c.elevation = elevation;
  c.distance = distance;
  for (int k = 0; k < 3; ++k) c.lookat[k] = lookat[k];
  return c;
}

CameraSpec CameraSpec::Model(const std::string& name) {
  CameraSpec c;
  c.kind = Kind::kModel;
  c.model_camera = name;
  return c;
}

CameraSpec CameraSpec::FromName(const std::string& name) {
  if (name == "track") return Track();
  if (name == "side") return Side();
  if (name == "front") return Front();
  return Model(name);
}

std::vector<std::string> CameraNames(const mjModel* m) {
  std::vector<std::string> names = {"track", "side", "front"};
  for (int i = 0; i < m->ncam; ++i) {
    const char* n = mj_id2name(m, mjOBJ_CAMERA, i);
    if (!n || !*n) continue;
    std::string s(n);
    if (s != "side" && s != "front") names.push_back(s);
  }
  return names;
}

int TrackedBody(const mjModel* m) {
  int b = mj_name2id(m, mjOBJ_BODY, "pelvis");
  if (b >= 0) return b;
  return m->nbody > 1 ? 1 : 0;
}

void ResolvedCamera::Update(const mjData* d) {
  if (follow_body >= 0) mju_copy3(cam.lookat, d->xpos + 3 * follow_body);
}

ResolvedCamera ResolveCamera(const mjModel* m, const CameraSpec& spec) {
  using Kind = CameraSpec::Kind;
  ResolvedCamera out;
  mjvCamera& cam = out.cam;
  mjv_defaultCamera(&cam);

  // side / front: a model camera of that name wins
  std::string model_name = spec.model_camera;
  if (spec.kind == Kind::kSide) model_name = "side";
  if (spec.kind == Kind::kFront) model_name = "front";
  if (spec.kind == Kind::kModel || spec.kind == Kind::kSide ||
      spec.kind == Kind::kFront) {
    int id = mj_name2id(m, mjOBJ_CAMERA, model_name.c_str());
    if (id >= 0) {
      cam.type = mjCAMERA_FIXED;
      cam.fixedcamid = id;
      return out;
    }
    if (spec.kind == Kind::kModel) {
      throw Error("render: unknown camera '" + model_name +
                  "'; valid cameras: " + JoinNames(CameraNames(m)));
    }
  }

  cam.azimuth = spec.azimuth;
  cam.elevation = spec.elevation;
  cam.distance = spec.distance;
  cam.type = mjCAMERA_FREE;
  if (spec.kind == Kind::kTrack) {
    out.follow_body = TrackedBody(m);
    return out;
  }

  // fixed free camera (kFree, or side / front without a model camera)
  if (std::isfinite(spec.lookat[0]) && std::isfinite(spec.lookat[1]) &&
      std::isfinite(spec.lookat[2])) {
    for (int k = 0; k < 3; ++k) cam.lookat[k] = spec.lookat[k];
  } else {
    BodyPosAtQpos0(m, TrackedBody(m), cam.lookat);
  }
  return out;
}

CameraSpec ParseCameraSpec(const std::string& name) {
  if (name.rfind("free:", 0) == 0) {
    double v[3];
    char tail;
    if (std::sscanf(name.c_str() + 5, "%lf,%lf,%lf%c", &v[0], &v[1], &v[2],
                    &tail) != 3 ||
        !(v[2] > 0)) {
      throw Error("camera '" + name +
                  "': a free camera is free:AZIMUTH,ELEVATION,DISTANCE "
                  "(degrees, degrees, metres > 0), e.g. free:135,-20,3");
    }
    // sscanf reads "nan" and "inf" too: a frame of such a camera is black
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(v[k]))
        throw Error("camera '" + name + "': " +
                    (k == 0   ? "AZIMUTH"
                     : k == 1 ? "ELEVATION"
                              : "DISTANCE") +
                    " is not a finite number");
    const double lookat[3] = {NAN, NAN, NAN};
    return CameraSpec::Free(v[0], v[1], v[2], lookat);
  }
  if (name.empty() || name == "track")
    return CameraSpec::Track(kTrackAzimuth, kTrackElevation, kTrackDistance);
  return CameraSpec::FromName(name);
}

}  // namespace kubir::render
