#include "mesh/platform.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "common/format.h"

namespace tmdfe::mesh {
namespace {

class Builder {
 public:
  explicit Builder(const PlatformParams& p) : p_(p) {}

  Platform run() {
    validate();
    out_.x_lines = grid_lines(forced_x_, 0.0, p_.length, hx_);
    out_.y_lines = grid_lines(forced_y_, -0.5 * p_.width, 0.5 * p_.width, hy_);
    if (p_.quadratic) {
      out_.x_lines = with_mid_lines(out_.x_lines);
      out_.y_lines = with_mid_lines(out_.y_lines);
    }
    const int nxl = static_cast<int>(out_.x_lines.size());
    const int nyl = static_cast<int>(out_.y_lines.size());
    for (int j = 0; j < nyl; ++j) {
      for (int i = 0; i < nxl; ++i) out_.mesh.add_node({out_.x_lines[i], out_.y_lines[j], 0.0});
    }
    make_deck(nxl, nyl);
    make_root(nyl);
    make_beams(nxl, nyl);
    make_braces();
    for (const PlatformPoint& pt : p_.points) {
      out_.mesh.add_set(pt.name,
                        {out_.deck_node(line_of(out_.x_lines, pt.x), line_of(out_.y_lines, pt.y))});
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& key, double value, const std::string& rule) const {
    throw input_error(p_.where, p_.key + "." + key, format_number(value) + "; expected " + rule);
  }
  [[noreturn]] void fail_name(const std::string& key, const std::string& name,
                              const std::string& rule) const {
    throw input_error(p_.where, p_.key + "." + key, "\"" + name + "\"; expected " + rule);
  }

  void positive(const std::string& key, double v) const {
    if (!(v > 0.0) || !std::isfinite(v)) fail(key, v, "a finite value > 0 (m)");
  }
  void in_range(const std::string& key, double v, double lo, double hi) const {
    if (!(v >= lo - tol_ && v <= hi + tol_)) {
      fail(key, v, "a value in [" + format_number(lo) + ", " + format_number(hi) + "] (m)");
    }
  }
  void new_name(const std::string& key, const std::string& name) {
    if (name.empty()) fail_name(key, name, "a non-empty name");
    if (!names_.insert(name).second) {
      fail_name(key, name, "a name not used by another member, point or built-in set");
    }
  }
  double centroid(const std::string& key, double depth, double from_top) const {
    positive(key + ".depth", depth);
    if (!(from_top >= 0.0 && from_top <= depth)) {
      fail(key + ".centroid_from_top", from_top, "a value in [0, depth] (m; 0 = depth/2)");
    }
    return from_top > 0.0 ? from_top : 0.5 * depth;
  }
  /// Offset from a deck node to the centroid of a beam under the deck (global, m).
  Vec3 beam_offset(double centroid_from_top) const {
    const double top = p_.node_plane == DeckNodePlane::mid_surface ? 0.5 * p_.thickness : 0.0;
    return Vec3(0.0, 0.0, -(top + centroid_from_top));
  }

  void validate() {
    positive("length", p_.length);
    positive("width", p_.width);
    positive("thickness", p_.thickness);
    tol_ = 1e-9 * std::max(p_.length, p_.width);
    if (p_.quadratic && p_.triangles) {
      throw input_error(p_.where, p_.key + ".element",
                        "9-node quads with triangles; expected one deck element type");
    }
    if (p_.element_size != 0.0) {
      positive("element_size", p_.element_size);
      if (p_.nx != 0 || p_.ny != 0) fail("nx", p_.nx, "0 when element_size is given");
      hx_ = hy_ = p_.element_size;
    } else {
      if (p_.nx < 1) fail("nx", p_.nx, "an integer >= 1 (or give element_size)");
      if (p_.ny < 1) fail("ny", p_.ny, "an integer >= 1 (or give element_size)");
      hx_ = p_.length / p_.nx;
      hy_ = p_.width / p_.ny;
    }
    const double half = 0.5 * p_.width;
    forced_x_ = {0.0, p_.length};
    forced_y_ = {-half, half};
    for (const char* reserved : {"root", "deck", "brace_feet"}) names_.insert(reserved);
    if (p_.edge_beam_depth != 0.0) {
      edge_centroid_ = centroid("edge_beam", p_.edge_beam_depth, p_.edge_beam_centroid_from_top);
      names_.insert("edge_beam_neg_y");
      names_.insert("edge_beam_pos_y");
    }
    for (std::size_t k = 0; k < p_.stiffeners.size(); ++k) {
      const std::string key = "stiffeners[" + std::to_string(k) + "]";
      const PlatformBeam& b = p_.stiffeners[k];
      new_name(key + ".name", b.name);
      centroid(key, b.depth, b.centroid_from_top);
      in_range(key + ".position", b.position, -half, half);
      forced_y_.push_back(b.position);
    }
    for (std::size_t k = 0; k < p_.cross_beams.size(); ++k) {
      const std::string key = "cross_beams[" + std::to_string(k) + "]";
      const PlatformBeam& b = p_.cross_beams[k];
      new_name(key + ".name", b.name);
      centroid(key, b.depth, b.centroid_from_top);
      in_range(key + ".position", b.position, 0.0, p_.length);
      forced_x_.push_back(b.position);
    }
    for (std::size_t k = 0; k < p_.root_points.size(); ++k) {
      const std::string key = "root_points[" + std::to_string(k) + "]";
      in_range(key, p_.root_points[k], -half, half);
      forced_y_.push_back(p_.root_points[k]);
    }
    for (std::size_t k = 0; k < p_.points.size(); ++k) {
      const std::string key = "points[" + std::to_string(k) + "]";
      const PlatformPoint& pt = p_.points[k];
      new_name(key + ".name", pt.name);
      in_range(key + ".x", pt.x, 0.0, p_.length);
      in_range(key + ".y", pt.y, -half, half);
      forced_x_.push_back(pt.x);
      forced_y_.push_back(pt.y);
    }
    for (std::size_t k = 0; k < p_.braces.size(); ++k) {
      const std::string key = "braces[" + std::to_string(k) + "]";
      const PlatformBrace& b = p_.braces[k];
      new_name(key + ".name", b.name);
      if (b.x <= tol_ || b.x > p_.length + tol_) {
        fail(key + ".x", b.x,
             "a value in (0, " + format_number(p_.length) + "] (m; not on the wall)");
      }
      in_range(key + ".y", b.y, -half, half);
      if (std::abs(b.wall_point.x()) > tol_)
        fail(key + ".wall_point.x", b.wall_point.x(), "0 (on the wall)");
      if (!(b.wall_point.z() < -tol_)) {
        fail(key + ".wall_point.z", b.wall_point.z(), "a value < 0 (below the deck nodes)");
      }
      if (b.divisions < 1) fail(key + ".divisions", b.divisions, "an integer >= 1");
      if (!beam_under(b.x, b.y)) {
        throw input_error(p_.where, p_.key + "." + key,
                          "top end (" + format_number(b.x) + ", " + format_number(b.y) +
                              ") is on no beam line; expected a point on an edge beam, "
                              "stiffener or cross beam");
      }
      forced_x_.push_back(b.x);
      forced_y_.push_back(b.y);
    }
  }

  /// Centroid offset of the first beam passing under deck point (x, y): edge beams,
  /// stiffeners, then cross beams. Null when none does.
  std::optional<Vec3> beam_under(double x, double y) const {
    const double half = 0.5 * p_.width;
    if (p_.edge_beam_depth != 0.0 && (std::abs(y + half) <= tol_ || std::abs(y - half) <= tol_)) {
      return beam_offset(edge_centroid_);
    }
    for (const PlatformBeam& b : p_.stiffeners) {
      if (std::abs(y - b.position) <= tol_) {
        return beam_offset(b.centroid_from_top > 0 ? b.centroid_from_top : 0.5 * b.depth);
      }
    }
    for (const PlatformBeam& b : p_.cross_beams) {
      if (std::abs(x - b.position) <= tol_) {
        return beam_offset(b.centroid_from_top > 0 ? b.centroid_from_top : 0.5 * b.depth);
      }
    }
    return std::nullopt;
  }

  /// Sorted forced coordinates in [lo, hi] (clusters within tol_ kept once, at their first
  /// value; the end clusters at lo and hi exactly), each interval split evenly into
  /// ceil(length / h) parts.
  std::vector<double> grid_lines(std::vector<double> forced, double lo, double hi, double h) const {
    for (double& c : forced) c = std::clamp(c, lo, hi);  // validated to within tol_ of it
    std::sort(forced.begin(), forced.end());
    std::vector<double> keep;
    for (double c : forced) {
      if (keep.empty() || c - keep.back() > tol_) keep.push_back(c);
    }
    TMDFE_ASSERT(keep.size() >= 2);
    keep.front() = lo;  // a point requested at hi − tol_/2 must not move the tip line
    keep.back() = hi;
    std::vector<double> lines{keep.front()};
    for (std::size_t k = 1; k < keep.size(); ++k) {
      const double a = keep[k - 1], b = keep[k];
      const int n = std::max(1, static_cast<int>(std::ceil((b - a) / h - 1e-9)));
      for (int s = 1; s < n; ++s) lines.push_back(a + (b - a) * s / n);
      lines.push_back(b);
    }
    return lines;
  }

  int line_of(const std::vector<double>& lines, double c) const {
    auto it = std::lower_bound(lines.begin(), lines.end(), c - tol_);
    TMDFE_ASSERT(it != lines.end() && std::abs(*it - c) <= tol_);
    return static_cast<int>(it - lines.begin());
  }

  static std::vector<double> with_mid_lines(const std::vector<double>& lines) {
    std::vector<double> out;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      if (k > 0) out.push_back(0.5 * (lines[k - 1] + lines[k]));
      out.push_back(lines[k]);
    }
    return out;
  }

  void make_deck(int nxl, int nyl) {
    std::vector<Index> all(out_.mesh.n_nodes());
    for (Index i = 0; i < out_.mesh.n_nodes(); ++i) all[i] = i;
    out_.mesh.add_set("deck", std::move(all));
    if (p_.quadratic) {
      make_deck9(nxl, nyl);
      return;
    }
    for (int j = 0; j + 1 < nyl; ++j) {
      for (int i = 0; i + 1 < nxl; ++i) {
        const Index a = out_.deck_node(i, j), b = out_.deck_node(i + 1, j);
        const Index c = out_.deck_node(i + 1, j + 1), d = out_.deck_node(i, j + 1);
        if (p_.triangles) {
          out_.deck.push_back({a, b, c, -1, -1, -1, -1, -1, -1});
          out_.deck.push_back({a, c, d, -1, -1, -1, -1, -1, -1});
        } else {
          out_.deck.push_back({a, b, c, d, -1, -1, -1, -1, -1});
        }
      }
    }
    out_.shell_offset = p_.node_plane == DeckNodePlane::underside ? 0.5 * p_.thickness : 0.0;
  }

  /// 9-node cells on the even lines: corners, mid-sides 12 23 34 41, centre.
  void make_deck9(int nxl, int nyl) {
    for (int j = 0; j + 2 < nyl; j += 2) {
      for (int i = 0; i + 2 < nxl; i += 2) {
        auto n = [&](int di, int dj) { return out_.deck_node(i + di, j + dj); };
        out_.deck.push_back(
            {n(0, 0), n(2, 0), n(2, 2), n(0, 2), n(1, 0), n(2, 1), n(1, 2), n(0, 1), n(1, 1)});
      }
    }
    out_.shell_offset = p_.node_plane == DeckNodePlane::underside ? 0.5 * p_.thickness : 0.0;
  }

  void make_root(int nyl) {
    std::vector<Index> root;
    if (p_.root_points.empty()) {
      for (int j = 0; j < nyl; ++j) root.push_back(out_.deck_node(0, j));
    } else {
      for (double y : p_.root_points) root.push_back(out_.deck_node(0, line_of(out_.y_lines, y)));
      std::sort(root.begin(), root.end());
      root.erase(std::unique(root.begin(), root.end()), root.end());
    }
    out_.mesh.add_set("root", std::move(root));
  }

  void add_line_member(const std::string& name, bool along_x, int fixed, int n, double c) {
    BeamMember m;
    m.name = name;
    m.offset = beam_offset(c);
    std::vector<Index> nodes;
    for (int k = 0; k < n; ++k)
      nodes.push_back(along_x ? out_.deck_node(k, fixed) : out_.deck_node(fixed, k));
    for (int k = 0; k + 1 < n; ++k) m.elements.push_back({nodes[k], nodes[k + 1]});
    out_.mesh.add_set(name, std::move(nodes));
    out_.beams.push_back(std::move(m));
  }

  void make_beams(int nxl, int nyl) {
    if (p_.edge_beam_depth != 0.0) {
      add_line_member("edge_beam_neg_y", true, 0, nxl, edge_centroid_);
      add_line_member("edge_beam_pos_y", true, nyl - 1, nxl, edge_centroid_);
    }
    for (const PlatformBeam& b : p_.stiffeners) {
      add_line_member(b.name, true, line_of(out_.y_lines, b.position), nxl,
                      b.centroid_from_top > 0 ? b.centroid_from_top : 0.5 * b.depth);
    }
    for (const PlatformBeam& b : p_.cross_beams) {
      add_line_member(b.name, false, line_of(out_.x_lines, b.position), nyl,
                      b.centroid_from_top > 0 ? b.centroid_from_top : 0.5 * b.depth);
    }
  }

  void make_braces() {
    std::vector<Index> feet;
    for (const PlatformBrace& b : p_.braces) {
      BraceMember m;
      m.name = b.name;
      m.deck_node = out_.deck_node(line_of(out_.x_lines, b.x), line_of(out_.y_lines, b.y));
      m.top_offset = *beam_under(b.x, b.y);
      const Vec3 top = out_.mesh.x(m.deck_node) + m.top_offset;
      const Vec3 axis = (top - b.wall_point).normalized();
      // Local z in the vertical plane of the brace; +x for a (near) vertical brace.
      m.up = std::abs(axis.z()) < 0.99 ? Vec3::UnitZ() : Vec3::UnitX();
      std::vector<Index> nodes;
      for (int s = 0; s < b.divisions; ++s) {
        const double t = static_cast<double>(s) / b.divisions;
        nodes.push_back(out_.mesh.add_node(b.wall_point + t * (top - b.wall_point)));
      }
      m.wall_node = nodes.front();
      nodes.push_back(m.deck_node);
      for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
        m.elements.push_back({nodes[k], nodes[k + 1]});
      feet.push_back(m.wall_node);
      std::sort(nodes.begin(), nodes.end());
      out_.mesh.add_set(b.name, std::move(nodes));
      out_.braces.push_back(std::move(m));
    }
    if (!feet.empty()) out_.mesh.add_set("brace_feet", std::move(feet));
  }

  const PlatformParams& p_;
  Platform out_;
  double tol_ = 0, hx_ = 0, hy_ = 0, edge_centroid_ = 0;
  std::vector<double> forced_x_, forced_y_;
  std::set<std::string> names_;
};

}  // namespace

Platform make_platform(const PlatformParams& params) { return Builder(params).run(); }

}  // namespace tmdfe::mesh
