// Terrain: the scenario's `terrain:` parts (scenarios/README.md) composed
// into boxes on the floor, written as MJCF geoms and merged into the scene
// when it is loaded (MuJoCo 2.2.2 has no mjSpec: the geoms are inserted into
// the scene's text, which is compiled from its own folder so its relative
// includes still resolve). `terrain: flat` adds nothing: the model is loaded
// exactly as before. The geoms are named `terrain_<part>_<i>`; the walk
// controller and the runner's contact checks find them by that prefix
// (sim/terrain_geoms.h). Heights and normals: analytic/terrain_surface.h.
// docs/TERRAIN.md describes the parts and the method.
#ifndef KUBIR_SIM_TERRAIN_H_
#define KUBIR_SIM_TERRAIN_H_

#include <cstdint>
#include <string>
#include <vector>

#include "analytic/terrain_surface.h"
#include "sim/mujoco_handles.h"

namespace kubir {

enum class TerrainKind { kSlope, kStairs, kRough, kPlatform };

// One part; the fields a kind does not use keep their defaults. Lengths in
// metres along x (the walking direction), angles in degrees.
struct TerrainPart {
  TerrainKind kind = TerrainKind::kPlatform;
  int line = 0;          // scenario line (messages)
  double start = 0.5;    // slope, stairs, rough: where it begins (x)
  double width = 2.0;    // extent across (y), centred on y = 0 (or `y`)
  double length = 2.0;   // slope: horizontal run; rough: extent along x
  double angle_deg = 0;  // slope: > 0 rises along +x, < 0 descends
  double landing = 1.0;  // slope, stairs: the flat top's length
  double rise = 0.15;    // stairs: step height
  double run = 0.30;     // stairs: tread depth
  int count = 5;         // stairs: steps
  bool up = true;        // stairs: climbs from `start` (false: descends)
  bool down = false;     // stairs, up: descends again after the landing
  double tile = 0.2;     // rough: tile edge
  double height = 0.03;  // rough: heights within level +- height;
                         // platform: its top
  double level = -1;     // rough: mean height (-1: `height`, so no tile
                         // lies below the floor)
  double x = 0, y = 0;   // platform: centre (x, y); stairs, slope, rough: y
  double size_x = 1, size_y = 1;  // platform: edge lengths
};

// the scenario's terrain: no parts is the flat floor
struct Terrain {
  std::vector<TerrainPart> parts;
  bool Flat() const { return parts.empty(); }
};

// the part kinds' names as written in a scenario
const char* TerrainKindName(TerrainKind kind);

// The boxes of the parts, in order, with each box's geom name
// (terrain_<kind>_<i>). Rough tiles are drawn from std::mt19937_64(seed).
struct NamedBox {
  std::string name;
  TerrainBox box;
};
std::vector<NamedBox> TerrainBoxes(const Terrain& terrain, std::uint64_t seed);

// the boxes as MJCF: an <asset> with the terrain's material and a
// <worldbody> with one geom per box (collides as the floor does)
std::string TerrainMjcf(const std::vector<NamedBox>& boxes);

// The scene `path` with the terrain merged in (inserted before its closing
// </mujoco>); compiled from the scene's folder. Throws kubir::Error naming
// the file on a compile error.
ModelPtr LoadModelWithTerrain(const std::string& path, const Terrain& terrain,
                              std::uint64_t seed);

}  // namespace kubir

#endif  // KUBIR_SIM_TERRAIN_H_
