// Small inline MJCF models for the render tests.
#ifndef KUBIR_TESTS_RENDER_TEST_MODELS_H_
#define KUBIR_TESTS_RENDER_TEST_MODELS_H_

namespace kubir::render::testing {

// A floor, a light, a red box "pelvis" on a free joint 0.5 m up, two model
// cameras. The floor is grey, far from the box colour.
inline constexpr const char* kBoxXml = R"(
<mujoco model="render_box">
  <visual><global offwidth="320" offheight="240"/></visual>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" rgba="0.5 0.5 0.5 1"/>
    <camera name="left_eye" pos="2 0.5 1" xyaxes="0 1 0 -0.4 0 1"/>
    <camera name="right_eye" pos="2 -0.5 1" xyaxes="0 1 0 -0.4 0 1"/>
    <body name="pelvis" pos="0 0 0.5">
      <freejoint name="root"/>
      <geom name="box" type="box" size="0.15 0.1 0.1" rgba="0.9 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
)";

}  // namespace kubir::render::testing

#endif  // KUBIR_TESTS_RENDER_TEST_MODELS_H_
