// Harmonic base motion (fem/base_motion.h): a single-DOF oscillator on a moving base against
// the closed-form transmissibility, uniform motion of a cantilever against its equivalent
// inertial load −M r a run as a force and against direct partitioning, and non-uniform
// motion by direct partitioning against the large-mass route.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "fem/base_motion.h"
#include "fem/loads.h"
#include "fem/section.h"
#include "fem/system.h"
#include "model_fixtures.h"

namespace tmdfe {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
const fem::Material kSteel{210e9, 0.3, 7850};

/// Dense solve of D(ω) q = f on the reduced system: D = K + i K_h − ω² M + iω C.
Eigen::VectorXcd solve(const fem::System& s, double omega, const Eigen::VectorXcd& f) {
  const Eigen::MatrixXcd D = Matrix(s.K).cast<Complex>() + Complex(0, 1) * Matrix(s.Kh) -
                             omega * omega * Matrix(s.M).cast<Complex>() +
                             Complex(0, omega) * Matrix(s.C);
  return D.partialPivLu().solve(f);
}

/// Full absolute motion for base excitation `b` alone: T q + offset.
Eigen::VectorXcd absolute(const fem::System& s, const fem::BaseExcitation& b, double omega) {
  return s.constraints.T() * solve(s, omega, b.reduced_load(omega)) + b.absolute_offset(omega);
}

/// Mass m on a spring k and dashpot c in z over a ground node (supported in every DOF); the
/// mass node moves along z only.
fem::Model oscillator_model(double m, double k, double zeta) {
  fem::Model model;
  model.mesh.add_node(Vec3::Zero(), "ground");
  model.mesh.add_node(Vec3(0.3, -0.2, 1.0), "mass");
  testing::fix_all(model, 0);
  for (int c : {0, 1, 3, 4, 5}) model.fixed.push_back({1, c});
  model.masses.push_back({1, m, Mat3::Zero(), Vec3::Zero()});
  fem::Spring sp;
  sp.n1 = 1;
  sp.n2 = 0;
  sp.location = Vec3(0.3, -0.2, 0.5);
  sp.k(2) = k;
  sp.c(2) = 2 * zeta * std::sqrt(k * m);
  model.springs.push_back(sp);
  return model;
}

struct Oscillator {
  double m = 2.0, k = 8.0e4, zeta = 0.07;
  fem::Model model = oscillator_model(m, k, zeta);
  fem::System s = fem::reduced_system(model, fem::Constraints(model), 0, 0);
  double omega_n() const { return std::sqrt(k / m); }
};

// |X/Y| = √((1 + (2ζr)²)/((1 − r²)² + (2ζr)²)), |Z/Y| = r²/√((1 − r²)² + (2ζr)²) (Chopra,
// Dynamics of Structures §3.6), r = ω/ω_n; by both formulations and from base displacement,
// velocity and acceleration phasors.
TEST(BaseMotion, OscillatorTransmissibilityMatchesClosedForm) {
  const Oscillator o;
  const Index z = fem::dof_index(1, 2);
  for (bool uniform : {true, false}) {
    for (auto q : {fem::MotionQuantity::displacement, fem::MotionQuantity::velocity,
                   fem::MotionQuantity::acceleration}) {
      for (double r = 0.1; r < 3.0; r += 0.137) {
        const double w = r * o.omega_n();
        const Complex Y = std::polar(1.0e-3, 0.4);  // base displacement phasor (m)
        fem::SupportMotion sm;
        sm.quantity = q;
        sm.amplitude(2) = q == fem::MotionQuantity::displacement ? Y
                          : q == fem::MotionQuantity::velocity   ? Complex(0, w) * Y
                                                                 : -w * w * Y;
        sm.uniform = uniform;
        if (!uniform) sm.dofs = {fem::dof_index(0, 2)};
        fem::BaseExcitation b(o.model, o.s);
        b.add(sm);
        const Eigen::VectorXcd u = absolute(o.s, b, w);
        const double tr = std::sqrt((1 + std::pow(2 * o.zeta * r, 2)) /
                                    (std::pow(1 - r * r, 2) + std::pow(2 * o.zeta * r, 2)));
        const double rel = r * r / std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * o.zeta * r, 2));
        EXPECT_NEAR(std::abs(u(z) / Y), tr, 1e-10 * tr) << "r = " << r;
        EXPECT_NEAR(std::abs((u(z) - b.rigid_motion(w)(z)) / Y), rel, 1e-10 * tr) << "r = " << r;
        EXPECT_NEAR(std::abs(b.rigid_motion(w)(z) - Y), 0.0, 1e-12 * std::abs(Y));
      }
    }
  }
}

/// A cantilever (RHS 60×40×4, 1.0 m, 10 elements) clamped at node 0 with a 5 kg end mass,
/// stiffness-proportional Rayleigh damping and a loss factor: K r = C r = 0 for rigid r.
fem::Model cantilever_model() {
  fem::Model model;
  const auto sec = fem::rect_hollow_section(0.06, 0.04, 0.004, kSteel.nu);
  testing::add_beam_line(model, 1.0, 10, sec, kSteel);
  for (fem::Beam& b : model.beams) b.loss_factor = 0.02;
  testing::fix_all(model, 0);
  model.masses.push_back({10, 5.0, Vec3(0.01, 0.02, 0.02).asDiagonal(), Vec3(0, 0, 0.05)});
  return model;
}

struct Cantilever {
  fem::Model model = cantilever_model();
  fem::System s = fem::reduced_system(model, fem::Constraints(model), 0, 2e-5);
};

// Uniform base acceleration a = (ax, 0, az): the relative response equals that of the
// ordinary force case f = −M r a, built independently as −gravity_load(M, a).
TEST(BaseMotion, UniformAccelerationEqualsInertialForceCase) {
  const Cantilever c;
  const Vec3 a(0.7, 0.0, -1.3);  // m/s², real
  fem::SupportMotion sm;
  sm.amplitude.head<3>() = a.cast<Complex>();
  fem::BaseExcitation b(c.model, c.s);
  b.add(sm);
  fem::HarmonicLoads force(c.model.n_dofs());
  force.add_vector(-fem::gravity_load(c.s.full.M, a), 0.0);
  const SparseMatrix Tt = c.s.constraints.T().transpose();
  for (double f_hz : {3.0, 17.0, 40.0, 95.0, 260.0}) {
    const double w = kTwoPi * f_hz;
    const Eigen::VectorXcd z_base =
        c.s.constraints.T() * solve(c.s, w, b.reduced_load(w)) + b.absolute_offset(w) -
        b.rigid_motion(w);
    const Eigen::VectorXcd z_force =
        c.s.constraints.T() * solve(c.s, w, Tt * force.at(w));
    EXPECT_LT((z_base - z_force).norm(), 1e-10 * z_force.norm()) << f_hz << " Hz";
  }
}

// A base rotation about a point away from the clamp (lever arms) and a translation: the
// relative formulation and direct partitioning of the clamp's DOFs give the same absolute
// motion, since K r = C r = 0 on the cantilever.
TEST(BaseMotion, UniformMotionRelativeAndPartitionedAgree) {
  const Cantilever c;
  fem::SupportMotion sm;
  sm.quantity = fem::MotionQuantity::displacement;
  sm.amplitude << 1e-3, Complex(0, 2e-4), -5e-4, 3e-3, std::polar(2e-3, 1.0), -1e-3;
  sm.about = Vec3(-0.4, 0.3, 0.2);
  fem::BaseExcitation relative(c.model, c.s), partitioned(c.model, c.s);
  relative.add(sm);
  sm.uniform = false;
  for (int d = 0; d < 6; ++d) sm.dofs.push_back(fem::dof_index(0, d));
  partitioned.add(sm);
  for (double f_hz : {2.0, 31.0, 120.0}) {
    const double w = kTwoPi * f_hz;
    const Eigen::VectorXcd u1 = absolute(c.s, relative, w), u2 = absolute(c.s, partitioned, w);
    EXPECT_LT((u1 - u2).norm(), 1e-9 * u2.norm()) << f_hz << " Hz";
    EXPECT_LT((relative.rigid_motion(w) - partitioned.rigid_motion(w)).norm(), 1e-15);
  }
}

/// Beam on two supports (node 0 clamped, node 10 held in every DOF but rx), with Rayleigh β,
/// a loss factor and a dashpot to the ground at mid-span; node 10 may be given a large mass
/// free along z instead of being held there.
fem::Model two_support_beam(double big_mass) {
  fem::Model m;
  const auto sec = fem::rect_hollow_section(0.06, 0.04, 0.004, kSteel.nu);
  testing::add_beam_line(m, 2.0, 10, sec, kSteel);
  for (fem::Beam& b : m.beams) b.loss_factor = 0.01;
  testing::fix_all(m, 0);
  for (int c : {0, 1, 4, 5}) m.fixed.push_back({10, c});
  if (big_mass > 0) {
    m.masses.push_back({10, big_mass, Mat3::Zero(), Vec3::Zero()});
  } else {
    m.fixed.push_back({10, 2});
  }
  fem::Spring sp;
  sp.n1 = 5;
  sp.location = m.mesh.x(5);
  sp.c(2) = 40.0;
  m.springs.push_back(sp);
  return m;
}

// Vertical motion of one support only (node 10's uz, acceleration phasor A): direct
// partitioning against the large-mass route, where node 10 is free along z with a mass
// M_L = 1e9 × the beam's and driven by the force M_L A (its motion is A/(−ω²) to within
// the mass ratio).
TEST(BaseMotion, PartitionedSupportMotionMatchesLargeMass) {
  const fem::Model held = two_support_beam(0);
  const fem::System s = fem::reduced_system(held, fem::Constraints(held), 0, 1e-5);
  const double beam_mass = s.mass.mass, big = 1e9 * beam_mass;
  const fem::Model loose = two_support_beam(big);
  const fem::System sl = fem::reduced_system(loose, fem::Constraints(loose), 0, 1e-5);
  const Complex A = std::polar(2.0, 0.3);
  fem::SupportMotion sm;
  sm.quantity = fem::MotionQuantity::acceleration;
  sm.amplitude(2) = A;
  sm.about = held.mesh.x(10);
  sm.uniform = false;
  sm.dofs = {fem::dof_index(10, 2)};
  fem::BaseExcitation b(held, s);
  b.add(sm);
  for (double f_hz : {4.0, 23.0, 77.0, 180.0}) {
    const double w = kTwoPi * f_hz;
    const Eigen::VectorXcd u = absolute(s, b, w);
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(loose.n_dofs());
    f(fem::dof_index(10, 2)) = big * A;
    const Eigen::VectorXcd ul = sl.constraints.T() * solve(sl, w, sl.constraints.T().transpose() * f);
    EXPECT_NEAR(std::abs(ul(fem::dof_index(10, 2)) - A / (-w * w)), 0, 1e-6 * std::abs(A) / (w * w));
    EXPECT_LT((u - ul).norm(), 1e-6 * ul.norm()) << f_hz << " Hz";
    EXPECT_GT((u - b.rigid_motion(w)).norm(), 1e-3 * u.norm());  // the beam does deform
  }
}

}  // namespace
}  // namespace tmdfe
