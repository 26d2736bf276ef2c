#include "sim/terrain.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace kubir {

namespace {

// every box reaches 5 cm below the floor: no face of it lies in the floor's
// plane, and a tile drawn at the floor's height still has a volume
constexpr double kBelowFloor = 0.05;
// a slope's ramp: a tilted box this thick [m]
constexpr double kRampThickness = 0.2;
constexpr double kPi = 3.14159265358979323846;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// an upright box from below the floor to `top`, over [x0, x1] x [y0, y1]
TerrainBox Block(double x0, double x1, double y0, double y1, double top) {
  TerrainBox b;
  const double bottom = -kBelowFloor;
  b.center =
      Eigen::Vector3d(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (top + bottom));
  b.half =
      Eigen::Vector3d(0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * (top - bottom));
  return b;
}

void AddStairs(const TerrainPart& p, std::vector<TerrainBox>* out) {
  const double y0 = p.y - 0.5 * p.width, y1 = p.y + 0.5 * p.width;
  const double top = p.count * p.rise;
  double x = p.start;
  if (p.up) {
    // steps 1 .. count-1, then the last step's tread runs on as the landing
    for (int k = 1; k < p.count; ++k, x += p.run)
      out->push_back(Block(x, x + p.run, y0, y1, k * p.rise));
    out->push_back(Block(x, x + p.run + p.landing, y0, y1, top));
    x += p.run + p.landing;
  } else {
    // the landing ends at `start`, where the descent begins
    out->push_back(Block(p.start - p.landing, p.start, y0, y1, top));
  }
  if (p.up && !p.down) return;
  // count drops: treads at (count-1) rise .. rise, then the floor
  for (int k = p.count - 1; k >= 1; --k, x += p.run)
    out->push_back(Block(x, x + p.run, y0, y1, k * p.rise));
}

void AddSlope(const TerrainPart& p, std::vector<TerrainBox>* out) {
  const double y0 = p.y - 0.5 * p.width, y1 = p.y + 0.5 * p.width;
  const double th = p.angle_deg * kPi / 180;
  const double h = p.length * std::tan(std::fabs(th));
  const double z0 = th > 0 ? 0 : h, z1 = th > 0 ? h : 0;
  // the plateau: after the ramp going up, before it going down
  if (th > 0)
    out->push_back(
        Block(p.start + p.length, p.start + p.length + p.landing, y0, y1, h));
  else
    out->push_back(Block(p.start - p.landing, p.start, y0, y1, h));
  // the ramp: a box pitched by -th about y whose top face runs from
  // (start, z0) to (start + length, z1)
  TerrainBox r;
  const double c = std::cos(th), s = std::sin(th);
  r.rot << c, 0, -s, 0, 1, 0, s, 0, c;  // columns: (c,0,s), y, (-s,0,c)
  const Eigen::Vector3d n = r.rot.col(2);
  r.half =
      Eigen::Vector3d(0.5 * p.length / c, 0.5 * p.width, 0.5 * kRampThickness);
  r.center = Eigen::Vector3d(p.start + 0.5 * p.length, p.y, 0.5 * (z0 + z1)) -
             0.5 * kRampThickness * n;
  out->push_back(r);
}

void AddRough(const TerrainPart& p, std::uint64_t seed,
              std::vector<TerrainBox>* out) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-p.height, p.height);
  const double level = p.level < 0 ? p.height : p.level;
  const int nx = static_cast<int>(std::ceil(p.length / p.tile - 1e-9));
  const int ny = static_cast<int>(std::ceil(p.width / p.tile - 1e-9));
  const double y0 = p.y - 0.5 * ny * p.tile;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const double x = p.start + i * p.tile, y = y0 + j * p.tile;
      out->push_back(Block(x, x + p.tile, y, y + p.tile, level + u(rng)));
    }
  }
}

}  // namespace

const char* TerrainKindName(TerrainKind kind) {
  switch (kind) {
    case TerrainKind::kSlope:
      return "slope";
    case TerrainKind::kStairs:
      return "stairs";
    case TerrainKind::kRough:
      return "rough";
    case TerrainKind::kPlatform:
      return "platform";
  }
  return "?";
}

std::vector<NamedBox> TerrainBoxes(const Terrain& terrain, std::uint64_t seed) {
  std::vector<NamedBox> out;
  for (size_t i = 0; i < terrain.parts.size(); ++i) {
    const TerrainPart& p = terrain.parts[i];
    std::vector<TerrainBox> boxes;
    switch (p.kind) {
      case TerrainKind::kStairs:
        AddStairs(p, &boxes);
        break;
      case TerrainKind::kSlope:
        AddSlope(p, &boxes);
        break;
      case TerrainKind::kRough:
        AddRough(p, seed, &boxes);
        break;
      case TerrainKind::kPlatform:
        boxes.push_back(Block(p.x - 0.5 * p.size_x, p.x + 0.5 * p.size_x,
                              p.y - 0.5 * p.size_y, p.y + 0.5 * p.size_y,
                              p.height));
        break;
    }
    for (size_t k = 0; k < boxes.size(); ++k) {
      out.push_back({std::string("terrain_") + TerrainKindName(p.kind) +
                         std::to_string(i) + "_" + std::to_string(k),
                     boxes[k]});
    }
  }
  return out;
}

std::string TerrainMjcf(const std::vector<NamedBox>& boxes) {
  std::ostringstream x;
  // two shades, box by box, so that every edge shows in a video
  x << "<asset>\n"
       "  <material name=\"terrain_a\" rgba=\"0.66 0.58 0.48 1\"/>\n"
       "  <material name=\"terrain_b\" rgba=\"0.56 0.50 0.42 1\"/>\n"
       "</asset>\n<worldbody>\n";
  for (size_t i = 0; i < boxes.size(); ++i) {
    const TerrainBox& b = boxes[i].box;
    const Eigen::Quaterniond q(b.rot);
    // collides as the floor does (scene.xml): with every robot geom
    x << "  <geom name=\"" << boxes[i].name << "\" type=\"box\" pos=\""
      << Num(b.center.x()) << " " << Num(b.center.y()) << " "
      << Num(b.center.z()) << "\" quat=\"" << Num(q.w()) << " " << Num(q.x())
      << " " << Num(q.y()) << " " << Num(q.z()) << "\" size=\""
      << Num(b.half.x()) << " " << Num(b.half.y()) << " " << Num(b.half.z())
      << "\" material=\"" << (i % 2 ? "terrain_b" : "terrain_a")
      << "\" contype=\"1\" conaffinity=\"1\" friction=\"1.0 0.02 0.001\"/>\n";
  }
  x << "</worldbody>\n";
  return x.str();
}

ModelPtr LoadModelWithTerrain(const std::string& path, const Terrain& terrain,
                              std::uint64_t seed) {
  std::ifstream in(path);
  if (!in) throw Error("model file '" + path + "': not found or not readable");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const size_t end = xml.rfind("</mujoco>");
  if (end == std::string::npos)
    throw Error("model file '" + path +
                "': no closing </mujoco> to add the terrain before");
  xml.insert(end, TerrainMjcf(TerrainBoxes(terrain, seed)));
  const size_t slash = path.find_last_of('/');
  const std::string dir =
      slash == std::string::npos ? std::string(".") : path.substr(0, slash);
  return LoadModelFromString(xml, "model file '" + path + "' with its terrain",
                             dir);
}

}  // namespace kubir
