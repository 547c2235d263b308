#include "mesh/gmsh_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <string_view>

#include "common/error.h"
#include "mesh/gmsh_lexer.h"

namespace tmdfe::mesh {
namespace {

using detail::Lexer;
using detail::Token;

using EntityKey = std::pair<int, int>;  // (dim, tag)

struct NamedTag {
  std::string name;
  int line = 0;
};

const char* type_description(long long type) {
  switch (type) {
    case 1:
      return "2-node line";
    case 2:
      return "3-node triangle";
    case 3:
      return "4-node quadrangle";
    case 4:
      return "4-node tetrahedron";
    case 5:
      return "8-node hexahedron";
    case 6:
      return "6-node prism";
    case 7:
      return "5-node pyramid";
    case 8:
      return "3-node second-order line";
    case 9:
      return "6-node second-order triangle";
    case 10:
      return "9-node second-order quadrangle";
    case 11:
      return "10-node second-order tetrahedron";
    case 15:
      return "1-node point";
    case 16:
      return "8-node second-order quadrangle";
    default:
      return "an element type";
  }
}

int type_dim(GmshElementType type) {
  switch (type) {
    case GmshElementType::point:
      return 0;
    case GmshElementType::line:
    case GmshElementType::line3:
      return 1;
    default:
      return 2;
  }
}

/// The parse state shared by the section readers.
class Reader {
 public:
  Reader(Lexer& lex, const GmshReadOptions& options) : lex_(lex), options_(options) {}

  GmshMesh run() {
    bool have[4] = {false, false, false, false};  // format, entities, nodes, elements
    if (lex_.at_end()) {
      throw InputError(lex_.here().str() +
                       ": the file is empty (or blank); expected an MSH 4.1 file with "
                       "$MeshFormat, $Entities, $Nodes and $Elements");
    }
    while (!lex_.at_end()) {
      const Token t = lex_.next("file", "a section header");
      if (t.text.size() < 2 || t.text[0] != '$') {
        lex_.fail(t, "file", "found '" + std::string(t.text) + "'; expected a section header");
      }
      const std::string name(t.text.substr(1));
      if (!have[0] && name != "MeshFormat") {
        lex_.fail(t, "file",
                  "found " + std::string(t.text) +
                      "; expected $MeshFormat first (is this a Gmsh .msh file?)");
      }
      if (name == "MeshFormat") {
        if (have[0]) lex_.fail(t, "$MeshFormat", "section appears twice");
        read_format();
        have[0] = true;
      } else if (name == "PhysicalNames") {
        read_physical_names();
      } else if (name == "Entities") {
        read_entities();
        have[1] = true;
      } else if (name == "Nodes") {
        if (!have[1]) lex_.fail(t, "$Nodes", "found before $Entities; expected $Entities first");
        if (have[2]) lex_.fail(t, "$Nodes", "section appears twice");
        read_nodes();
        have[2] = true;
      } else if (name == "Elements") {
        if (!have[2]) lex_.fail(t, "$Elements", "found before $Nodes; expected $Nodes first");
        if (have[3]) lex_.fail(t, "$Elements", "section appears twice");
        read_elements();
        have[3] = true;
      } else {
        skip_section(t, name);  // $NodeData, $Periodic, ...: the manual lets readers skip them
      }
    }
    const char* names[4] = {"$MeshFormat", "$Entities", "$Nodes", "$Elements"};
    for (int i = 0; i < 4; ++i) {
      if (!have[i]) {
        throw InputError(lex_.here(), names[i],
                         "missing section (the file ends here); expected an MSH 4.1 file "
                         "with $MeshFormat, $Entities, $Nodes and $Elements");
      }
    }
    check_geometry();
    check_orientation();
    return assemble();
  }

 private:
  void read_format() {
    const std::string key = "$MeshFormat";
    const Token version = lex_.next(key, "the format version");
    if (version.text != "4.1") {
      lex_.fail(version, key,
                "MSH version " + std::string(version.text) +
                    " is not supported; expected 4.1 (Gmsh: -format msh41, or "
                    "Mesh.MshFileVersion = 4.1;)");
    }
    const Token type = lex_.next(key, "the file type (0 = ASCII)");
    if (type.text == "1") {
      lex_.fail(type, key,
                "binary MSH is not supported; expected ASCII (file type 0; Gmsh: "
                "Mesh.Binary = 0;)");
    }
    if (type.text != "0") {
      lex_.fail(type, key, "file type '" + std::string(type.text) + "'; expected 0 (ASCII)");
    }
    lex_.integer_in(key, "the data size", 1, 16);
    lex_.expect_end("MeshFormat");
  }

  void read_physical_names() {
    const std::string key = "$PhysicalNames";
    const long long n = lex_.integer_in(key, "the number of physical names", 0, 1 << 30);
    for (long long i = 0; i < n; ++i) {
      const int dim = static_cast<int>(lex_.integer_in(key, "a physical group dimension", 0, 3));
      const long long tag = lex_.integer_in(key, "a physical tag", 1, 1LL << 31);
      const Token name = lex_.next(key, "a quoted physical name");
      if (name.text.size() < 2 || name.text.front() != '"' || name.text.back() != '"') {
        lex_.fail(name, key, "found '" + std::string(name.text) + "'; expected a quoted name");
      }
      const std::string s(name.text.substr(1, name.text.size() - 2));
      if (s.empty()) lex_.fail(name, key, "empty physical name; expected a non-empty name");
      const EntityKey k{dim, static_cast<int>(tag)};
      if (physical_names_.count(k)) {
        lex_.fail(name, key,
                  "physical group (dim " + std::to_string(dim) + ", tag " + std::to_string(tag) +
                      ") is named twice");
      }
      for (const auto& [other, named] : physical_names_) {
        if (named.name == s) {
          lex_.fail(name, key,
                    "name \"" + s + "\" is used by two physical groups (also at line " +
                        std::to_string(named.line) + "); expected unique names");
        }
      }
      physical_names_[k] = {s, name.line};
    }
    lex_.expect_end("PhysicalNames");
  }

  void read_entities() {
    const std::string key = "$Entities";
    long long counts[4];
    const char* what[4] = {"the number of points", "the number of curves", "the number of surfaces",
                           "the number of volumes"};
    for (int d = 0; d < 4; ++d) counts[d] = lex_.integer_in(key, what[d], 0, 1 << 30);
    for (int d = 0; d < 4; ++d) {
      for (long long i = 0; i < counts[d]; ++i) {
        const Token at = lex_.next(key, "an entity tag");
        long long tag = 0;
        const auto [end, ec] =
            std::from_chars(at.text.data(), at.text.data() + at.text.size(), tag);
        if (ec != std::errc() || end != at.text.data() + at.text.size() || tag <= 0) {
          lex_.fail(at, key,
                    "'" + std::string(at.text) + "'; expected a positive entity tag" +
                        (at.text.starts_with("$") ? " (the section holds fewer "
                                                    "entities than its header declares)"
                                                  : ""));
        }
        const int n_coords = d == 0 ? 3 : 6;  // point: x y z; others: bounding box
        for (int c = 0; c < n_coords; ++c) lex_.real(key, "an entity coordinate");
        const long long n_phys = lex_.integer_in(key, "the number of physical tags", 0, 1 << 20);
        std::vector<int> phys;
        for (long long p = 0; p < n_phys; ++p) {
          phys.push_back(static_cast<int>(lex_.integer(key, "a physical tag")));
        }
        if (d > 0) {
          const long long n_bound =
              lex_.integer_in(key, "the number of bounding entities", 0, 1 << 30);
          for (long long b = 0; b < n_bound; ++b) lex_.integer(key, "a bounding entity tag");
        }
        const EntityKey k{d, static_cast<int>(tag)};
        if (entities_.count(k)) {
          lex_.fail(at, key,
                    "entity (dim " + std::to_string(d) + ", tag " + std::to_string(tag) +
                        ") is defined twice");
        }
        entities_[k] = std::move(phys);
      }
    }
    lex_.expect_end("Entities");
  }

  const std::vector<int>& entity(const Token& at, const std::string& key, int dim, long long tag) {
    auto it = entities_.find({dim, static_cast<int>(tag)});
    if (it == entities_.end()) {
      lex_.fail(at, key,
                "entity (dim " + std::to_string(dim) + ", tag " + std::to_string(tag) +
                    ") is not in $Entities");
    }
    return it->second;
  }

  void read_nodes() {
    const std::string key = "$Nodes";
    const long long n_blocks = lex_.integer_in(key, "the number of entity blocks", 0, 1 << 30);
    const Token total_at = lex_.next(key, "the number of nodes");
    const long long total = parse_count(total_at, key);
    const long long min_tag = lex_.integer(key, "the minimum node tag");
    const long long max_tag = lex_.integer(key, "the maximum node tag");
    for (long long b = 0; b < n_blocks; ++b) {
      const Token block_at = lex_.next(key, "an entity dimension");
      const int dim = static_cast<int>(parse_count(block_at, key));
      const long long etag = lex_.integer(key, "an entity tag");
      if (dim > 3) lex_.fail(block_at, key, std::to_string(dim) + "; expected dimension 0..3");
      entity(block_at, key, dim, etag);
      const bool parametric = lex_.integer_in(key, "the parametric flag (0 or 1)", 0, 1) == 1;
      const long long n = lex_.integer_in(key, "the number of nodes in the block", 0, 1 << 30);
      const std::size_t first = node_tags_.size();
      for (long long i = 0; i < n; ++i) {
        const Token t = lex_.next(key, "a node tag");
        const long long tag = parse_count(t, key);
        if (total > 0 && (tag < min_tag || tag > max_tag)) {
          lex_.fail(t, key,
                    "node tag " + std::to_string(tag) + " outside the header's range [" +
                        std::to_string(min_tag) + ", " + std::to_string(max_tag) + "]");
        }
        if (!node_index_.emplace(tag, static_cast<Index>(node_tags_.size())).second) {
          lex_.fail(t, key, "node tag " + std::to_string(tag) + " appears twice");
        }
        node_tags_.push_back(tag);
      }
      for (long long i = 0; i < n; ++i) {
        const std::string nkey = key + ": node " + std::to_string(node_tags_[first + i]);
        const SourceLocation at = lex_.here();
        Vec3 x;
        for (int c = 0; c < 3; ++c) x[c] = lex_.real(nkey, "a node coordinate (m)");
        if (parametric) {
          for (int c = 0; c < dim; ++c) lex_.real(nkey, "a parametric coordinate");
        }
        // One node per line: extra values mean a wrong parametric flag or a corrupt line.
        if (!lex_.line_is_done()) {
          throw InputError(at, nkey,
                           std::string("more values than x y z") +
                               (parametric ? " and its parametric coordinates" : "") +
                               " on the line; expected " +
                               std::to_string(parametric ? 3 + dim : 3));
        }
        coords_.push_back(x);
      }
      TMDFE_ASSERT(coords_.size() == first + static_cast<std::size_t>(n));
    }
    if (static_cast<long long>(node_tags_.size()) != total) {
      lex_.fail(total_at, key,
                "header declares " + std::to_string(total) + " nodes but its blocks hold " +
                    std::to_string(node_tags_.size()));
    }
    lex_.expect_end("Nodes");
  }

  void read_elements() {
    const std::string key = "$Elements";
    const long long n_blocks = lex_.integer_in(key, "the number of entity blocks", 0, 1 << 30);
    const Token total_at = lex_.next(key, "the number of elements");
    const long long total = parse_count(total_at, key);
    lex_.integer(key, "the minimum element tag");
    lex_.integer(key, "the maximum element tag");
    long long seen = 0;
    std::set<long long> tags;
    for (long long b = 0; b < n_blocks; ++b) {
      const Token block_at = lex_.next(key, "an entity dimension");
      const int dim = static_cast<int>(parse_count(block_at, key));
      const long long etag = lex_.integer(key, "an entity tag");
      if (dim > 3) lex_.fail(block_at, key, std::to_string(dim) + "; expected dimension 0..3");
      const std::vector<int> phys = entity(block_at, key, dim, etag);
      const Token type_at = lex_.next(key, "an element type");
      const long long type = parse_count(type_at, key);
      const long long n = lex_.integer_in(key, "the number of elements in the block", 0, 1 << 30);
      const bool supported =
          type == 1 || type == 2 || type == 3 || type == 8 || type == 9 || type == 10 || type == 15;
      for (long long i = 0; i < n; ++i, ++seen) {
        const Token t = lex_.next(key, "an element tag");
        const long long tag = parse_count(t, key);
        if (!tags.insert(tag).second) {
          lex_.fail(t, key, "element tag " + std::to_string(tag) + " appears twice");
        }
        if (!supported) {
          const std::string msg = "element " + std::to_string(tag) + ": Gmsh element type " +
                                  std::to_string(type) + " (" + type_description(type) + ")";
          if (!options_.skip_unsupported) {
            lex_.fail(t, key,
                      msg +
                          " is not supported; expected 1 (2-node line), 2 (3-node "
                          "triangle), 3 (4-node quadrangle), 8 (3-node second-order line), "
                          "9 (6-node second-order triangle), 10 (9-node second-order "
                          "quadrangle) or 15 (point)");
          }
          warnings_.push_back(lex_.where(t).str() + ": " + msg + " skipped");
          lex_.skip_line();
          continue;
        }
        GmshElement e;
        e.type = static_cast<GmshElementType>(type);
        if (type_dim(e.type) != dim) {
          lex_.fail(type_at, key,
                    "element type " + std::to_string(type) + " (" + type_description(type) +
                        ") in an entity of dimension " + std::to_string(dim) +
                        "; expected dimension " + std::to_string(type_dim(e.type)));
        }
        e.tag = tag;
        e.entity_dim = dim;
        e.entity_tag = static_cast<int>(etag);
        e.physical_tags = phys;
        e.line = t.line;
        read_element_nodes(t, key + ": element " + std::to_string(tag), e);
        elements_.push_back(std::move(e));
      }
    }
    if (seen != total) {
      lex_.fail(total_at, key,
                "header declares " + std::to_string(total) + " elements but its blocks hold " +
                    std::to_string(seen));
    }
    lex_.expect_end("Elements");
  }

  /// The node tags of element e (of type e.type), on the line of its tag `t`, as node indices.
  void read_element_nodes(const Token& t, const std::string& ekey, GmshElement& e) {
    const long long type = static_cast<long long>(e.type);
    for (int k = 0; k < n_element_nodes(e.type); ++k) {
      const Token nt = lex_.next(ekey, "a node tag");
      if (nt.line != t.line) {
        lex_.fail(nt, ekey,
                  "line ended after " + std::to_string(k) + " node tags; expected " +
                      std::to_string(n_element_nodes(e.type)) + " for a " +
                      type_description(type));
      }
      const long long node_tag = parse_count(nt, ekey);
      auto it = node_index_.find(node_tag);
      if (it == node_index_.end()) {
        lex_.fail(nt, ekey,
                  "unknown node tag " + std::to_string(node_tag) + "; expected a tag from $Nodes");
      }
      e.nodes.push_back(it->second);
    }
    if (!lex_.line_is_done()) {
      lex_.fail(t, ekey,
                "more than " + std::to_string(n_element_nodes(e.type)) +
                    " node tags; expected exactly that many for a " + type_description(type));
    }
  }

  void skip_section(const Token& start, const std::string& name) {
    const std::string end = "$End" + name;
    while (!lex_.at_end()) {
      if (lex_.next("$" + name, end).text == end) return;
    }
    lex_.fail(start, "$" + name, "section never ends; expected " + end);
  }

  /// A non-negative integer (tags and counts).
  long long parse_count(const Token& t, const std::string& key) const {
    long long v = -1;
    const auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (ec != std::errc() || end != t.text.data() + t.text.size() || v < 0) {
      std::string msg(1, '\'');  // built by appends: g++ 12 warns (-Wrestrict) on "'" + s
      msg.append(t.text).append("' is not a non-negative integer");
      if (t.text.starts_with("$")) msg += " (the section holds fewer entries than declared)";
      lex_.fail(t, key, msg);
    }
    return v;
  }

  [[noreturn]] void element_error(const GmshElement& e, const std::string& what) const {
    throw InputError(lex_.where_line(e.line), "$Elements: element " + std::to_string(e.tag), what);
  }

  std::string node_tag(Index node) const { return std::to_string(node_tags_[node]); }

  void check_geometry() const;
  void check_orientation() const;
  GmshMesh assemble();

  Lexer& lex_;
  const GmshReadOptions& options_;
  std::map<EntityKey, NamedTag> physical_names_;
  std::map<EntityKey, std::vector<int>> entities_;
  std::vector<long long> node_tags_;
  std::unordered_map<long long, Index> node_index_;
  std::vector<Vec3> coords_;
  std::vector<GmshElement> elements_;
  std::vector<std::string> warnings_;
};

void Reader::check_geometry() const {
  Eigen::AlignedBox3d box;
  for (const Vec3& x : coords_) box.extend(x);
  const double diag = coords_.empty() ? 0.0 : box.diagonal().norm();
  const double tol = options_.degenerate_tol;
  for (const GmshElement& e : elements_) {
    const std::size_t n = e.nodes.size();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (e.nodes[i] == e.nodes[j]) {
          element_error(e, "node tag " + node_tag(e.nodes[i]) + " appears twice; expected " +
                               std::to_string(n) + " distinct nodes");
        }
      }
    }
    // Shape checks on the corners (second-order nodes: only distinctness, above).
    const std::size_t nc = static_cast<std::size_t>(n_corner_nodes(e.type));
    auto x = [&](std::size_t i) -> const Vec3& { return coords_[e.nodes[i % nc]]; };
    double longest2 = 0.0;
    for (std::size_t i = 0; i < nc; ++i)
      longest2 = std::max(longest2, (x(i + 1) - x(i)).squaredNorm());
    if (e.type == GmshElementType::line || e.type == GmshElementType::line3) {
      if (std::sqrt(longest2) <= tol * diag) {
        element_error(e, "zero-length line (nodes " + node_tag(e.nodes[0]) + " and " +
                             node_tag(e.nodes[1]) + " coincide)");
      }
    } else if (e.type == GmshElementType::triangle || e.type == GmshElementType::triangle6) {
      const Vec3 a = (x(1) - x(0)).cross(x(2) - x(0));
      if (a.norm() <= 2.0 * tol * longest2) element_error(e, "zero-area triangle");
    } else if (e.type == GmshElementType::quad || e.type == GmshElementType::quad9) {
      // Area of a (possibly warped) bilinear quad = ½|d₁ × d₂| with the diagonals d₁, d₂;
      // its direction is the quad's mean normal.
      const Vec3 a = (x(2) - x(0)).cross(x(3) - x(1));
      if (a.norm() <= 2.0 * tol * longest2)
        element_error(e, "zero-area or self-intersecting quadrangle (its diagonals are parallel)");
      const Vec3 normal = a.normalized();
      for (std::size_t i = 0; i < 4; ++i) {
        // Signed corner area (e_next × e_prev)·n̂: positive at every corner of a convex quad
        // numbered counter-clockwise about n̂.
        const double corner = (x(i + 1) - x(i)).cross(x(i + 3) - x(i)).dot(normal);
        if (corner <= tol * longest2) {
          element_error(e, "non-convex or self-intersecting quadrangle (corner at node " +
                               node_tag(e.nodes[i]) + "); expected a convex quadrangle");
        }
      }
      auto fold = [&](std::size_t i) {  // fold angle along diagonal (i, i+2), degrees
        const Vec3 n1 = (x(i + 1) - x(i)).cross(x(i + 2) - x(i)).normalized();
        const Vec3 n2 = (x(i + 2) - x(i)).cross(x(i + 3) - x(i)).normalized();
        return std::acos(std::clamp(n1.dot(n2), -1.0, 1.0)) * 180.0 / std::numbers::pi;
      };
      const double warp = std::max(fold(0), fold(1));
      if (warp > options_.max_warp_deg) {
        std::ostringstream msg;
        msg << "warped quadrangle: fold angle " << warp << " deg between its triangle halves; "
            << "expected at most " << options_.max_warp_deg << " deg (GmshReadOptions::"
            << "max_warp_deg)";
        element_error(e, msg.str());
      }
    }
  }
}

void Reader::check_orientation() const {
  // Two surface elements sharing an edge agree in orientation when they run the edge in
  // opposite directions. Propagate a sign over each edge-connected patch (edges shared by
  // exactly two elements; T-junctions are skipped), then report the minority.
  std::vector<Index> surface;
  for (Index i = 0; i < static_cast<Index>(elements_.size()); ++i) {
    if (elements_[i].entity_dim == 2) surface.push_back(i);
  }
  std::map<std::pair<Index, Index>, std::vector<std::pair<Index, int>>> edges;
  for (Index s = 0; s < static_cast<Index>(surface.size()); ++s) {
    const auto& nodes = elements_[surface[s]].nodes;
    const std::size_t nc = static_cast<std::size_t>(n_corner_nodes(elements_[surface[s]].type));
    for (std::size_t k = 0; k < nc; ++k) {
      const Index a = nodes[k], b = nodes[(k + 1) % nc];
      edges[{std::min(a, b), std::max(a, b)}].push_back({s, a < b ? 1 : -1});
    }
  }
  std::vector<std::vector<std::pair<Index, int>>> adjacent(surface.size());  // (other, relation)
  for (const auto& [edge, users] : edges) {
    if (users.size() != 2) continue;
    const GmshElement& e0 = elements_[surface[users[0].first]];
    const GmshElement& e1 = elements_[surface[users[1].first]];
    if (!options_.orientation_across_entities && e0.entity_tag != e1.entity_tag) continue;
    const int relation = users[0].second == users[1].second ? -1 : 1;
    adjacent[users[0].first].push_back({users[1].first, relation});
    adjacent[users[1].first].push_back({users[0].first, relation});
  }
  std::vector<int> sign(surface.size(), 0);
  for (Index start = 0; start < static_cast<Index>(surface.size()); ++start) {
    if (sign[start] != 0) continue;
    std::vector<Index> patch{start};
    sign[start] = 1;
    for (std::size_t q = 0; q < patch.size(); ++q) {
      for (const auto& [other, relation] : adjacent[patch[q]]) {
        const int want = sign[patch[q]] * relation;
        if (sign[other] == 0) {
          sign[other] = want;
          patch.push_back(other);
        } else if (sign[other] != want) {
          element_error(elements_[surface[other]],
                        "its surface patch cannot be oriented consistently (non-orientable); "
                        "expected every shared edge run in opposite directions");
        }
      }
    }
    Index flipped = 0;
    for (Index s : patch) flipped += sign[s] < 0 ? 1 : 0;
    if (flipped == 0) continue;
    const int minority = 2 * flipped <= static_cast<Index>(patch.size()) ? -1 : 1;
    Index first = -1;
    for (Index s : patch) {
      if (sign[s] == minority && (first < 0 || s < first)) first = s;
    }
    const GmshElement& bad = elements_[surface[first]];
    const Index n_bad = minority < 0 ? flipped : static_cast<Index>(patch.size()) - flipped;
    element_error(bad, "inverted relative to its neighbours (surface " +
                           std::to_string(bad.entity_tag) + "; " + std::to_string(n_bad) + " of " +
                           std::to_string(patch.size()) +
                           " elements of its patch face the other way); expected one normal "
                           "direction (Gmsh: ReverseMesh Surface{...};)");
  }
}

GmshMesh Reader::assemble() {
  GmshMesh out;
  std::set<EntityKey> groups;
  for (const auto& [k, phys] : entities_) {
    for (int p : phys) groups.insert({k.first, p});
  }
  for (const auto& [k, named] : physical_names_) groups.insert(k);
  std::map<EntityKey, std::string> names;
  for (const EntityKey& g : groups) {
    auto it = physical_names_.find(g);
    const std::string name = it != physical_names_.end() ? it->second.name
                                                         : "physical_" + std::to_string(g.first) +
                                                               "_" + std::to_string(g.second);
    names[g] = name;
    out.physical_groups.push_back({g.first, g.second, name});
  }
  std::map<std::string, std::set<Index>> node_sets;
  for (const auto& [g, name] : names) {
    node_sets[name];
    out.element_groups[name];
  }
  for (Index i = 0; i < static_cast<Index>(elements_.size()); ++i) {
    const GmshElement& e = elements_[i];
    for (int p : e.physical_tags) {
      const std::string& name = names.at({e.entity_dim, p});
      out.element_groups[name].push_back(i);
      node_sets[name].insert(e.nodes.begin(), e.nodes.end());
    }
  }
  // Name a node after the single-node 0-D group holding it (first group wins).
  std::vector<std::string> node_names(coords_.size());
  for (const auto& [g, name] : names) {
    const auto& set = node_sets[name];
    if (g.first == 0 && set.size() == 1 && node_names[*set.begin()].empty()) {
      node_names[*set.begin()] = name;
    }
  }
  for (std::size_t i = 0; i < coords_.size(); ++i) out.mesh.add_node(coords_[i], node_names[i]);
  for (auto& [name, set] : node_sets) out.mesh.add_set(name, {set.begin(), set.end()});
  out.node_tags = std::move(node_tags_);
  out.node_index = std::move(node_index_);
  out.elements = std::move(elements_);
  out.warnings = std::move(warnings_);
  return out;
}

}  // namespace

int n_element_nodes(GmshElementType type) {
  switch (type) {
    case GmshElementType::line:
      return 2;
    case GmshElementType::triangle:
      return 3;
    case GmshElementType::quad:
      return 4;
    case GmshElementType::line3:
      return 3;
    case GmshElementType::triangle6:
      return 6;
    case GmshElementType::quad9:
      return 9;
    case GmshElementType::point:
      return 1;
  }
  return 0;
}

int n_corner_nodes(GmshElementType type) {
  switch (type) {
    case GmshElementType::line3:
      return 2;
    case GmshElementType::triangle6:
      return 3;
    case GmshElementType::quad9:
      return 4;
    default:
      return n_element_nodes(type);
  }
}

GmshMesh parse_gmsh(std::istream& in, const std::string& file, const GmshReadOptions& options) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  Lexer lex(buffer.str(), file);
  Reader reader(lex, options);
  return reader.run();
}

GmshMesh read_gmsh(const std::string& path, const GmshReadOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(SourceLocation{path}, "file", "is a directory; expected a Gmsh MSH 4.1 file");
  }
  std::ifstream in(path);
  if (!in) {
    throw InputError(SourceLocation{path}, "file",
                     std::string("cannot open the Gmsh mesh for reading (") + std::strerror(errno) +
                         ")");
  }
  return parse_gmsh(in, path, options);
}

}  // namespace tmdfe::mesh
