#include "fem/model.h"

#include "fem/mass_element.h"

namespace tmdfe::fem {

const char* dof_name(int component) {
  static const char* names[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  return (component >= 0 && component < 6) ? names[component] : "?";
}

std::string Model::dof_label(Index dof) const {
  return "node " + mesh.node_label(dof / kDofsPerNode) + ", " + dof_name(dof % kDofsPerNode);
}

Matrix rigid_body_modes(const mesh::Mesh& mesh, const Vec3& point) {
  Matrix R = Matrix::Zero(kDofsPerNode * mesh.n_nodes(), 6);
  for (Index n = 0; n < mesh.n_nodes(); ++n) {
    const Vec3 r = mesh.x(n) - point;
    for (int j = 0; j < 3; ++j) {
      R(dof_index(n, j), j) = 1.0;
      // rotation about axis e_j: u = e_j × r = −skew(r) e_j, θ = e_j
      R.block<3, 1>(dof_index(n, 0), 3 + j) = -skew(r).col(j);
      R(dof_index(n, 3 + j), 3 + j) = 1.0;
    }
  }
  return R;
}

}  // namespace tmdfe::fem
