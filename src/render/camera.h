// Camera choice for offscreen rendering: a tracking camera on the pelvis,
// fixed side / front views, any model camera by name, or a free camera.
#ifndef KUBIR_RENDER_CAMERA_H_
#define KUBIR_RENDER_CAMERA_H_

#include <mujoco/mujoco.h>

#include <cmath>
#include <string>
#include <vector>

namespace kubir::render {

// MuJoCo camera angles: azimuth 0 looks along +x (from behind the robot),
// 90 along +y; negative elevation looks down. Distances in metres.
struct CameraSpec {
  enum class Kind { kTrack, kSide, kFront, kFree, kModel };
  Kind kind = Kind::kTrack;
  std::string model_camera;  // kModel: camera name in the model

  double azimuth = 225;  // front-left of a robot facing +x
  double elevation = -15;
  double distance = 2.5;
  // kFree (and kSide / kFront without a model camera): point looked at; NaN:
  // the tracked body's position at qpos0.
  double lookat[3] = {NAN, NAN, NAN};

  // Free camera following the pelvis (body "pelvis", else body 1).
  static CameraSpec Track(double azimuth = 225, double elevation = -15,
                          double distance = 2.5);
  // Model camera "side" / "front" if the model has one, else a fixed free
  // camera looking at the pelvis's qpos0 position from +y / +x.
  static CameraSpec Side(double distance = 3.0);
  static CameraSpec Front(double distance = 3.0);
  // Fixed free camera.
  static CameraSpec Free(double azimuth, double elevation, double distance,
                         const double lookat[3]);
  // Any camera defined in the model.
  static CameraSpec Model(const std::string& name);
  // "track", "side", "front" or a model camera name (checked when the
  // renderer resolves it).
  static CameraSpec FromName(const std::string& name);
};

// The --camera / outputs.video.camera value: "track" (or empty: the track
// camera framing KUBIR head to soles at 16:9), "side", "front", any model
// camera, or a free camera "free:AZIMUTH,ELEVATION,DISTANCE" [deg, deg, m]
// looking at the pelvis's start position. Throws kubir::Error on bad syntax.
CameraSpec ParseCameraSpec(const std::string& name);

// Names accepted by CameraSpec::FromName for this model: track, side, front
// and the model's named cameras.
std::vector<std::string> CameraNames(const mjModel* m);

// Body the track / side / front cameras aim at: "pelvis", else body 1 (the
// world body 0 when the model has no other body).
int TrackedBody(const mjModel* m);

// A camera ready for mjv_updateScene. The track camera is a free camera
// whose lookat is set to the followed body's position before every frame
// (stateless: MuJoCo's own tracking camera is not used).
struct ResolvedCamera {
  mjvCamera cam;
  int follow_body = -1;  // >= 0: set cam.lookat = d->xpos[follow_body]

  // Updates the lookat from d (no-op for fixed cameras).
  void Update(const mjData* d);
};

// Resolves spec against m; throws kubir::Error naming the valid cameras when
// a model camera does not exist.
ResolvedCamera ResolveCamera(const mjModel* m, const CameraSpec& spec);

}  // namespace kubir::render

#endif  // KUBIR_RENDER_CAMERA_H_
