#include "compare/sagittal_map.h"

#include <cmath>
#include <map>

#include "sim/mujoco_handles.h"

namespace kubir {

namespace {

int RequireBody(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (id < 0) throw Error("sagittal map: model has no body '" + name + "'");
  return id;
}

int RequireJoint(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (id < 0) throw Error("sagittal map: model has no joint '" + name + "'");
  return id;
}

// a world point in the frame of a link whose joint is at p (world x, z) and
// whose "along" axis is world +z at qpos0: along = dz, perp (counter-clockwise
// from along in the (x, z) plane) = -dx
Eigen::Vector2d InLink(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  return {q.y() - p.y(), -(q.x() - p.x())};
}

}  // namespace

SagittalMap MakeSagittalMap(const mjModel* m, const std::string& support) {
  SagittalMap map;
  map.support = support;
  map.swing = support == "left" ? "right" : "left";
  const std::string& s = map.support;
  const std::string& w = map.swing;

  // q1..q6 and their joints
  const std::string names[6] = {s + "_ankle_pitch", s + "_knee",
                                s + "_thigh",       w + "_thigh",
                                w + "_knee",        w + "_ankle_pitch"};
  for (int i = 0; i < 6; ++i) {
    map.joint[i] = RequireJoint(m, names[i]);
    map.sign[i] = i < 3 ? 1.0 : -1.0;
  }
  map.offset[0] = M_PI / 2;

  // the first body of each group; every body joins its nearest listed
  // ancestor (-1: the fixed support foot)
  const std::map<int, int> group = {{RequireBody(m, s + "_ankle_link"), -1},
                                    {RequireBody(m, s + "_shank_link"), 0},
                                    {RequireBody(m, s + "_thigh_link"), 1},
                                    {RequireBody(m, "pelvis"), 2},
                                    {RequireBody(m, w + "_thigh_link"), 3},
                                    {RequireBody(m, w + "_shank_link"), 4},
                                    {RequireBody(m, w + "_ankle_link"), 5},
                                    {RequireBody(m, "trunk"), 6}};
  map.support_foot = RequireBody(m, s + "_foot");

  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  map.body_link.assign(m->nbody, -1);
  for (int b = 1; b < m->nbody; ++b) {
    int a = b;
    while (a > 0 && group.find(a) == group.end()) a = m->body_parentid[a];
    map.body_link[b] = a > 0 ? group.at(a) : -1;
  }

  // joint points (x, z) of the 7 links; link 7's is the trunk body origin
  std::array<Eigen::Vector2d, 7> jp;
  for (int i = 0; i < 6; ++i) {
    const mjtNum* a = d->xanchor + 3 * map.joint[i];
    jp[i] = {a[0], a[2]};
  }
  const int trunk = RequireBody(m, "trunk");
  jp[6] = {d->xpos[3 * trunk], d->xpos[3 * trunk + 2]};
  map.origin = jp[0];

  // mass, COM and inertia about y of each link (parallel axes in x–z)
  std::array<double, 7> mass{};
  std::array<Eigen::Vector2d, 7> mc;
  for (auto& v : mc) v.setZero();
  for (int b = 1; b < m->nbody; ++b) {
    const int l = map.body_link[b];
    if (l < 0) continue;
    const double mb = m->body_mass[b];
    mass[l] += mb;
    mc[l] += mb * Eigen::Vector2d(d->xipos[3 * b], d->xipos[3 * b + 2]);
  }
  std::array<double, 7> inertia{};
  for (int l = 0; l < 7; ++l) mc[l] /= mass[l];
  for (int b = 1; b < m->nbody; ++b) {
    const int l = map.body_link[b];
    if (l < 0) continue;
    // I_yy in the world = sum_k R_yk^2 I_k (R = ximat, principal inertia)
    const mjtNum* R = d->ximat + 9 * b;
    double iyy = 0;
    for (int k = 0; k < 3; ++k)
      iyy += R[3 + k] * R[3 + k] * m->body_inertia[3 * b + k];
    const Eigen::Vector2d c(d->xipos[3 * b], d->xipos[3 * b + 2]);
    inertia[l] += iyy + m->body_mass[b] * (c - mc[l]).squaredNorm();
  }
  mj_deleteData(d);

  // the tree: parents of variant (b); each joint at its point of the parent
  const int parent[7] = {-1, 0, 1, 2, 3, 4, 2};
  for (int l = 0; l < 7; ++l) {
    const int p = parent[l];
    const Eigen::Vector2d at =
        p < 0 ? Eigen::Vector2d::Zero() : InLink(jp[p], jp[l]);
    const Eigen::Vector2d com = InLink(jp[l], mc[l]);
    planar::Link link =
        planar::AtPoint(p, at.x(), at.y(), 0.0, com.x(), mass[l], inertia[l]);
    link.com_perp = com.y();
    map.links.push_back(link);
  }
  // link lengths (joint to the next joint on the chain), for reference
  for (int l = 0; l < 7; ++l) {
    for (int c = 0; c < 7; ++c) {
      if (parent[c] == l && c != 3) {
        map.links[l].length = map.links[c].attach_along;
      }
    }
  }
  return map;
}

planar::Tree SagittalTree(const SagittalMap& map, double g) {
  return planar::Tree(map.links, g);
}

}  // namespace kubir
