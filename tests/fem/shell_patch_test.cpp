// Patch tests on the distorted MacNeal–Harder (1985) patch: 0.24 × 0.12 with interior nodes
// at (0.04,0.02), (0.18,0.03), (0.16,0.08), (0.08,0.08). Boundary nodes take the exact field;
// the interior nodes and the element resultants must reproduce it to round-off. Run for
// quads and triangles, in the x–y plane and rotated into a general 3D plane.
#include <gtest/gtest.h>

#include <random>

#include "fem/assembly.h"
#include "fem/shell_element.h"

namespace tmdfe::fem {
namespace {

const Material kMat{1e6, 0.25, 1.0};  // MacNeal–Harder patch material
constexpr double kT = 0.001;

struct Patch {
  Model model;
  Mat3 Q;      // rotation of the patch plane
  Vec3 shift;  // and its translation
};

Patch make_patch(bool triangles, bool rotated) {
  Patch p;
  p.Q = Mat3::Identity();
  p.shift = Vec3::Zero();
  if (rotated) {
    p.Q = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    p.shift = Vec3(0.3, -0.2, 0.5);
  }
  const double xy[8][2] = {{0, 0},       {0.24, 0},    {0.24, 0.12}, {0, 0.12},
                           {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  for (const auto& c : xy) p.model.mesh.add_node(p.Q * Vec3(c[0], c[1], 0) + p.shift);
  const int quads[5][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  for (const auto& q : quads) {
    Shell s;
    s.thickness = kT;
    s.material = kMat;
    if (triangles) {
      s.nodes = {q[0], q[1], q[2], -1};
      p.model.shells.push_back(s);
      s.nodes = {q[0], q[2], q[3], -1};
      p.model.shells.push_back(s);
    } else {
      s.nodes = {q[0], q[1], q[2], q[3]};
      p.model.shells.push_back(s);
    }
  }
  return p;
}

/// Exact local field at (x, y) of the patch plane: 6 local DOFs.
using Field = Vec6 (*)(double x, double y);

/// Constant membrane strain (ε_x = ε_y = 1e-3, γ_xy = 1e-3) plus a rigid in-plane rotation
/// ω = 2e-4 carried by the drilling DOF.
Vec6 membrane_field(double x, double y) {
  const double w = 2e-4;
  Vec6 u = Vec6::Zero();
  u << 1e-3 * (x + y / 2) - w * y, 1e-3 * (y + x / 2) + w * x, 0, 0, 0, w;
  return u;
}

/// Constant curvature w = 1e-3 (x² + xy + y²)/2, θx = w,y, θy = −w,x (no shear).
Vec6 bending_field(double x, double y) {
  Vec6 u = Vec6::Zero();
  u << 0, 0, 1e-3 * (x * x + x * y + y * y) / 2, 1e-3 * (y + x / 2), -1e-3 * (x + y / 2), 0;
  return u;
}

/// Solves with the four corner nodes prescribed; returns the max error over interior DOFs
/// relative to the field's magnitude.
double patch_error(const Patch& p, Field field) {
  const SparseMatrix K = assemble(p.model).K;
  const Matrix Kd(K);
  const Index n = p.model.n_dofs();
  Vector exact(n);
  for (Index i = 0; i < p.model.mesh.n_nodes(); ++i) {
    const Vec3 local = p.Q.transpose() * (p.model.mesh.x(i) - p.shift);
    const Vec6 u = field(local.x(), local.y());
    exact.segment<3>(6 * i) = p.Q * u.head<3>();
    exact.segment<3>(6 * i + 3) = p.Q * u.tail<3>();
  }
  // Interior nodes 4..7 free, corners prescribed.
  const Index nf = 24, nb = n - nf;
  const Matrix Kff = Kd.bottomRightCorner(nf, nf);
  const Matrix Kfb = Kd.bottomLeftCorner(nf, nb);
  const Vector uf = Kff.ldlt().solve(-Kfb * exact.head(nb));
  return (uf - exact.tail(nf)).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
}

class ShellPatch : public ::testing::TestWithParam<std::tuple<bool, bool>> {};

TEST_P(ShellPatch, MembraneConstantStrainReproducedExactly) {
  const auto [tri, rot] = GetParam();
  const Patch p = make_patch(tri, rot);
  EXPECT_LT(patch_error(p, membrane_field), 1e-9);
  // Resultants: N = D_m ε in every element (the frame differs per element, so compare the
  // invariant N₁₁ + N₂₂ = E t/(1−ν) (ε_x + ε_y)/... = E t (ε_x + ε_y)/(1 − ν)).
  const SparseMatrix K = assemble(p.model).K;
  for (const Shell& s : p.model.shells) {
    const int nn = s.n_nodes();
    Eigen::Matrix<double, 24, 1> u = Eigen::Matrix<double, 24, 1>::Zero();
    std::array<Vec3, 4> x;
    for (int i = 0; i < nn; ++i) {
      x[i] = p.model.mesh.x(s.nodes[i]);
      const Vec3 l = p.Q.transpose() * (x[i] - p.shift);
      const Vec6 f = membrane_field(l.x(), l.y());
      u.segment<3>(6 * i) = p.Q * f.head<3>();
      u.segment<3>(6 * i + 3) = p.Q * f.tail<3>();
    }
    const ShellResultants r =
        nn == 4 ? shell_quad_resultants(x, kT, kMat, 0.0, u)
                : shell_tri_resultants({x[0], x[1], x[2]}, kT, kMat, 0.0, u.head<18>());
    const double trace = kMat.E * kT * 2e-3 / (1 - kMat.nu);
    EXPECT_NEAR(r.N(0) + r.N(1), trace, 1e-9 * trace);
  }
}

TEST_P(ShellPatch, BendingConstantCurvatureReproducedExactly) {
  const auto [tri, rot] = GetParam();
  EXPECT_LT(patch_error(make_patch(tri, rot), bending_field), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(QuadsAndTriangles, ShellPatch,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool()),
                         [](const auto& test_info) {
                           return std::string(std::get<0>(test_info.param) ? "Triangles"
                                                                           : "Quads") +
                                  (std::get<1>(test_info.param) ? "Rotated" : "Flat");
                         });

}  // namespace
}  // namespace tmdfe::fem
