#include "mesh/select.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace tmdfe::mesh {
namespace {

std::vector<Index> sorted_unique(std::vector<Index> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

/// The nodes to search, ascending; every candidate must be a node of the mesh.
std::vector<Index> search_list(const Mesh& mesh, const std::vector<Index>* candidates,
                               const SelectContext& context) {
  if (!candidates) {
    std::vector<Index> all(mesh.n_nodes());
    for (Index i = 0; i < mesh.n_nodes(); ++i) all[i] = i;
    return all;
  }
  for (Index c : *candidates) {
    if (c < 0 || c >= mesh.n_nodes()) {
      throw input_error(context.where, context.key,
                        "candidate node index " + std::to_string(c) + "; expected 0.." +
                            std::to_string(mesh.n_nodes() - 1));
    }
  }
  return sorted_unique(*candidates);
}

void check_tolerance(double tol, const SelectContext& context) {
  if (!(tol >= 0.0) || !std::isfinite(tol)) {
    std::ostringstream msg;
    msg << "tolerance " << tol << "; expected a finite value >= 0 (m)";
    throw input_error(context.where, context.key, msg.str());
  }
}

std::string str(const Vec3& x) {
  std::ostringstream s;
  s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return s.str();
}

}  // namespace

std::vector<Index> nodes_in_box(const Mesh& mesh, const Vec3& min, const Vec3& max, double tol,
                                const std::vector<Index>* candidates,
                                const SelectContext& context) {
  check_tolerance(tol, context);
  if (!(min.array() <= max.array()).all()) {
    throw input_error(context.where, context.key,
                      "box min " + str(min) + ", max " + str(max) + "; expected min <= max");
  }
  std::vector<Index> out;
  for (Index i : search_list(mesh, candidates, context)) {
    const Vec3& x = mesh.x(i);
    if ((x.array() >= min.array() - tol).all() && (x.array() <= max.array() + tol).all()) {
      out.push_back(i);
    }
  }
  return out;
}

std::vector<Index> nodes_on_plane(const Mesh& mesh, const Vec3& point, const Vec3& normal,
                                  double tol, const std::vector<Index>* candidates,
                                  const SelectContext& context) {
  check_tolerance(tol, context);
  const double length = normal.norm();
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw input_error(context.where, context.key,
                      "plane normal " + str(normal) + "; expected a non-zero vector");
  }
  const Vec3 n = normal / length;
  std::vector<Index> out;
  for (Index i : search_list(mesh, candidates, context)) {
    if (std::abs((mesh.x(i) - point).dot(n)) <= tol) out.push_back(i);
  }
  return out;
}

NearestNode nearest_node(const Mesh& mesh, const Vec3& point, const NearestOptions& options,
                         const SelectContext& context) {
  if (options.max_distance) check_tolerance(*options.max_distance, context);
  NearestNode best{-1, std::numeric_limits<double>::infinity()};
  for (Index i : search_list(mesh, options.candidates, context)) {
    const double d = (mesh.x(i) - point).norm();
    if (d < best.distance) best = {i, d};  // strict: ties keep the lower index
  }
  if (best.node < 0) {
    throw input_error(context.where, context.key,
                      "point " + str(point) + ": no candidate nodes to choose from");
  }
  if (options.max_distance && best.distance > *options.max_distance) {
    std::ostringstream msg;
    msg << "point " << str(point) << ": nearest node " << mesh.node_label(best.node) << " at "
        << str(mesh.x(best.node)) << " is " << best.distance << " m away; expected within "
        << *options.max_distance << " m";
    throw input_error(context.where, context.key, msg.str());
  }
  return best;
}

std::vector<Index> set_union(std::vector<Index> a, std::vector<Index> b) {
  a.insert(a.end(), b.begin(), b.end());
  return sorted_unique(std::move(a));
}

std::vector<Index> set_intersection(std::vector<Index> a, std::vector<Index> b) {
  a = sorted_unique(std::move(a));
  b = sorted_unique(std::move(b));
  std::vector<Index> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace tmdfe::mesh
