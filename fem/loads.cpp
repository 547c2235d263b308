#include "fem/loads.h"

#include "common/error.h"
#include "fem/shell_element.h"

namespace tmdfe::fem {

Vector gravity_load(const SparseMatrix& M, const Vec3& acceleration) {
  TMDFE_ASSERT(M.rows() % kDofsPerNode == 0);
  Vector r = Vector::Zero(M.rows());
  for (Index node = 0; node < M.rows() / kDofsPerNode; ++node) {
    r.segment<3>(dof_index(node, 0)) = acceleration;
  }
  return M * r;
}

Vector pressure_load(const Model& model, const std::vector<double>& pressure) {
  TMDFE_ASSERT(pressure.size() == model.shells.size());
  Vector f = Vector::Zero(model.n_dofs());
  for (std::size_t e = 0; e < model.shells.size(); ++e) {
    const Shell& s = model.shells[e];
    const int n = s.n_nodes();
    Eigen::Matrix<double, 24, 1> fe = Eigen::Matrix<double, 24, 1>::Zero();
    if (n == 4) {
      std::array<Vec3, 4> x;
      for (int i = 0; i < 4; ++i) x[i] = model.mesh.x(s.nodes[i]);
      shell_quad_pressure(x, pressure[e], s.offset, fe);
    } else {
      std::array<Vec3, 3> x;
      for (int i = 0; i < 3; ++i) x[i] = model.mesh.x(s.nodes[i]);
      Vec18 f18;
      shell_tri_pressure(x, pressure[e], s.offset, f18);
      fe.head<18>() = f18;
    }
    for (int i = 0; i < n; ++i) f.segment<6>(dof_index(s.nodes[i], 0)) += fe.segment<6>(6 * i);
  }
  return f;
}

void add_point_load(Vector& f, Index node, const Vec6& load) {
  TMDFE_ASSERT(f.size() >= dof_index(node, 0) + kDofsPerNode);
  f.segment<6>(dof_index(node, 0)) += load;
}

}  // namespace tmdfe::fem
