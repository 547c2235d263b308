#pragma once
/// \file Node selection by geometry: box, plane, nearest node; set union and intersection.
/// Every result is in ascending node index (deterministic whatever the mesh order), and a
/// bad argument (negative tolerance, zero normal, inverted box) is an InputError naming
/// `key`, so the caller can pass the case-file key the query came from. Linear scans: the
/// queries are few (points named in a case file); a k-d tree (nanoflann) would pay only for
/// thousands of queries on a large mesh.
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/types.h"
#include "mesh/mesh.h"

namespace tmdfe::mesh {

/// Where a selection query came from, for error messages ("platform.mounts[2]").
struct SelectContext {
  SourceLocation where;
  std::string key = "selection";
};

/// Nodes with min − tol ≤ x ≤ max + tol in every coordinate (m). `candidates` (any order,
/// duplicates allowed) restricts the search; null = all nodes. Requires min ≤ max, tol ≥ 0.
std::vector<Index> nodes_in_box(const Mesh& mesh, const Vec3& min, const Vec3& max, double tol,
                                const std::vector<Index>* candidates = nullptr,
                                const SelectContext& context = {});

/// Nodes within distance `tol` (m) of the plane through `point` with normal `normal`
/// (any length > 0): |(x − point)·n̂| ≤ tol.
std::vector<Index> nodes_on_plane(const Mesh& mesh, const Vec3& point, const Vec3& normal,
                                  double tol, const std::vector<Index>* candidates = nullptr,
                                  const SelectContext& context = {});

struct NearestNode {
  Index node = -1;
  double distance = 0;  ///< m
};

struct NearestOptions {
  const std::vector<Index>* candidates = nullptr;  ///< null = all nodes
  /// InputError when the nearest node is farther than this (m); unset = no limit.
  std::optional<double> max_distance;
};

/// Nearest node to `point` (ties: the lowest index). InputError when there is no candidate
/// or the nearest is farther than max_distance (the message gives the distance found).
NearestNode nearest_node(const Mesh& mesh, const Vec3& point, const NearestOptions& options = {},
                         const SelectContext& context = {});

/// Sorted, duplicate-free union and intersection of two node lists (any order on input).
std::vector<Index> set_union(std::vector<Index> a, std::vector<Index> b);
std::vector<Index> set_intersection(std::vector<Index> a, std::vector<Index> b);

}  // namespace tmdfe::mesh
