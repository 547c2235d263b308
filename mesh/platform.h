#pragma once
/// \file Parametric cantilevered platform: a rectangular deck plate sticking out of a wall,
/// with eccentric beams underneath and optional knee braces back to the wall. Produces plain
/// connectivity (the mesh layer knows no fem types); the caller makes fem::Shell from `deck`
/// and fem::Beam from the members, with offset1/offset2 = the member's offsets.
///
/// Frame (SI, m): x along the cantilever, root (wall) at x = 0, tip at x = length; y across,
/// deck from y = −width/2 to +width/2; z up. Deck nodes lie in the plane z = 0.
/// Hand-written tensor-product grid (too simple to need a mesher).
#include <array>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/types.h"
#include "mesh/mesh.h"

namespace tmdfe::mesh {

/// A straight beam under the deck: along x at y = position (longitudinal stiffener), or
/// along y at x = position (cross beam), over the full deck.
struct PlatformBeam {
  std::string name;
  double position = 0;  ///< m: y of a stiffener, x of a cross beam
  double depth = 0;     ///< m, section depth below the deck's underside (> 0)
  /// m, distance from the beam's top face down to its centroid; 0 = depth/2 (symmetric).
  double centroid_from_top = 0;
};

/// A knee brace or leg: a straight beam from `wall_point` (on the wall, x = 0, below the
/// deck) up to the centroid of the deck beam passing under deck point (x, y); where beams
/// cross, the first of: edge beams, stiffeners, cross beams.
struct PlatformBrace {
  std::string name;
  Vec3 wall_point = Vec3::Zero();  ///< m; x must be 0, z below the deck nodes
  double x = 0, y = 0;             ///< m, deck position of the top end: on a beam line
  int divisions = 4;               ///< beam elements along the brace (≥ 1)
};

/// A point the model needs a node at (a mount, an absorber candidate, a sensor).
struct PlatformPoint {
  std::string name;
  double x = 0, y = 0;  ///< m, on the deck
};

/// Where the deck nodes sit through the thickness.
enum class DeckNodePlane {
  mid_surface,  ///< nodes on the deck's mid-surface: shell offset 0
  underside     ///< nodes on the deck's underside (beam tops): shell offset +t/2
};

struct PlatformParams {
  double length = 0;     ///< m, cantilever length (x)
  double width = 0;      ///< m, deck width (y)
  double thickness = 0;  ///< m, deck plate thickness
  /// m, target element size (every element side ≤ it). 0 = use nx, ny: the size targets
  /// length/nx and width/ny. Give one or the other.
  double element_size = 0;
  int nx = 0, ny = 0;
  /// Two edge beams along x at y = ∓width/2, named "edge_beam_neg_y" / "edge_beam_pos_y";
  /// depth 0 = none.
  double edge_beam_depth = 0;
  double edge_beam_centroid_from_top = 0;  ///< m, 0 = depth/2
  std::vector<PlatformBeam> stiffeners;    ///< longitudinal beams along x at y = position
  std::vector<PlatformBeam> cross_beams;   ///< beams along y at x = position
  std::vector<PlatformBrace> braces;
  /// y (m) of the clamped root points at x = 0; empty = clamp the whole root edge.
  std::vector<double> root_points;
  std::vector<PlatformPoint> points;
  bool triangles = false;  ///< split each grid cell into two triangles along (i,j)–(i+1,j+1)
  /// 9-node quads (MITC9): grid lines also at every cell's mid-lines, so beams along the
  /// deck run through the cells' corner and mid-side nodes (two beam elements per cell side).
  /// Not with triangles.
  bool quadratic = false;
  DeckNodePlane node_plane = DeckNodePlane::mid_surface;
  /// Where the parameters came from and their key path, for error messages.
  SourceLocation where;
  std::string key = "platform";
};

/// A deck beam: consecutive node pairs along its line; `offset` (m, global) from each deck
/// node to the beam centroid, the same at both ends of every element: offset1 = offset2.
struct BeamMember {
  std::string name;
  std::vector<std::array<Index, 2>> elements;
  Vec3 up = Vec3::UnitZ();  ///< fem::Beam::up: local z vertical, so Iy bends in the x–z plane
  Vec3 offset = Vec3::Zero();
};

/// A brace: node pairs from the wall node up to the deck node. Its intermediate nodes lie on
/// the true brace line; only the last element's second end (the deck node) is offset, by
/// `top_offset` (the centroid offset of the deck beam it meets): offset2 of that element.
struct BraceMember {
  std::string name;
  std::vector<std::array<Index, 2>> elements;
  Vec3 up = Vec3::UnitZ();
  Vec3 top_offset = Vec3::Zero();
  Index wall_node = -1;
  Index deck_node = -1;
};

struct Platform {
  /// Deck nodes first, node (i, j) at index j·n_x_lines + i, then brace nodes. Node sets:
  /// "root" (nodes to clamp), "deck", one per beam and brace member (its nodes), "brace_feet"
  /// (wall ends of the braces, when there are braces), one per requested point (its node).
  Mesh mesh;
  /// Deck elements, counter-clockwise about +z, unused entries −1: quads [a, b, c, d],
  /// triangles [a, b, c], 9-node quads corners, mid-sides 12 23 34 41, centre (Gmsh order).
  std::vector<std::array<Index, 9>> deck;
  double shell_offset = 0;  ///< m, fem::Shell::offset for the deck elements
  std::vector<BeamMember> beams;
  std::vector<BraceMember> braces;
  /// Node line coordinates, ascending (m); with `quadratic`, the cells' mid-lines too (cell
  /// corners on the even lines).
  std::vector<double> x_lines, y_lines;
  Index deck_node(int i, int j) const { return j * static_cast<Index>(x_lines.size()) + i; }
};

/// Builds the platform. Grid lines pass through every requested coordinate (beam lines,
/// points, root points, brace tops); each interval between them is split evenly into the
/// fewest elements no longer than the target size. Coordinates closer than 1e-9 × max(length,
/// width) count as one line. Throws InputError (key path such as
/// "platform.cross_beams[1].position") for a non-positive size, a coordinate off the deck,
/// a brace not ending on a beam, duplicate names, ...
Platform make_platform(const PlatformParams& params);

}  // namespace tmdfe::mesh
