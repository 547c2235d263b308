#include "fem/model_io.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace tmdfe::fem {

namespace {

// The element structs hold doubles, indices, fixed-size Eigen matrices (plain arrays of
// doubles) and std::arrays: copied byte for byte. Standard layout and no pointers is what
// makes that valid; a member with heap storage would break the static_asserts' intent, so a
// new member of such a kind must be serialised field by field here.
template <class T>
constexpr bool kPlain = std::is_standard_layout_v<T> && !std::is_pointer_v<T>;
static_assert(kPlain<Beam> && kPlain<Shell> && kPlain<PointMass> && kPlain<Spring> &&
              kPlain<RigidLink> && kPlain<FixedDof> && kPlain<Rotor> && kPlain<Vec3>);

constexpr std::uint64_t kMagic = 0x314c444d45464d54ULL;  // "TMFEMDL1"

template <class T>
void put(std::string& out, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out.append(reinterpret_cast<const char*>(v.data()), n * sizeof(T));
}

class Reader {
 public:
  explicit Reader(std::string_view b) : b_(b) {}
  std::uint64_t word() {
    std::uint64_t w = 0;
    take(&w, sizeof w);
    return w;
  }
  template <class T>
  void get(std::vector<T>& v) {
    const std::uint64_t n = word();
    if (n > (b_.size() - pos_) / sizeof(T)) throw std::runtime_error("model bytes truncated");
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  bool at_end() const { return pos_ == b_.size(); }

 private:
  void take(void* p, std::size_t n) {
    if (n > b_.size() - pos_) throw std::runtime_error("model bytes truncated");
    std::memcpy(p, b_.data() + pos_, n);
    pos_ += n;
  }
  std::string_view b_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string serialize_model(const Model& model) {
  std::string out;
  out.append(reinterpret_cast<const char*>(&kMagic), sizeof kMagic);
  put(out, model.mesh.coordinates());
  put(out, model.beams);
  put(out, model.shells);
  put(out, model.masses);
  put(out, model.springs);
  put(out, model.links);
  put(out, model.fixed);
  put(out, model.rotors);
  return out;
}

Model deserialize_model(std::string_view bytes) {
  Reader r(bytes);
  if (r.word() != kMagic) throw std::runtime_error("not a serialised tmdfe model");
  Model m;
  std::vector<Vec3> x;
  r.get(x);
  for (const Vec3& p : x) m.mesh.add_node(p);
  r.get(m.beams);
  r.get(m.shells);
  r.get(m.masses);
  r.get(m.springs);
  r.get(m.links);
  r.get(m.fixed);
  r.get(m.rotors);
  if (!r.at_end()) throw std::runtime_error("model bytes have trailing data");
  return m;
}

}  // namespace tmdfe::fem
