#include "fem/model_io.h"

#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "common/byte_stream.h"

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

}  // namespace

std::string serialize_model(const Model& model) {
  ByteWriter w;
  w.pod(kMagic);
  w.array(model.mesh.coordinates());
  w.array(model.beams);
  w.array(model.shells);
  w.array(model.masses);
  w.array(model.springs);
  w.array(model.links);
  w.array(model.fixed);
  w.array(model.rotors);
  return w.take();
}

Model deserialize_model(std::string_view bytes) {
  ByteReader r(bytes, "model bytes");
  if (r.pod<std::uint64_t>() != kMagic) throw std::runtime_error("not a serialised tmdfe model");
  Model m;
  std::vector<Vec3> x;
  r.array(x);
  for (const Vec3& p : x) m.mesh.add_node(p);
  r.array(m.beams);
  r.array(m.shells);
  r.array(m.masses);
  r.array(m.springs);
  r.array(m.links);
  r.array(m.fixed);
  r.array(m.rotors);
  r.end();
  return m;
}

}  // namespace tmdfe::fem
