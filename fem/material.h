#pragma once
/// \file Isotropic linear-elastic material (SI: Pa, kg/m³).
namespace tmdfe::fem {

struct Material {
  double E = 0.0;    ///< Young's modulus (Pa)
  double nu = 0.0;   ///< Poisson's ratio
  double rho = 0.0;  ///< density (kg/m³)
  double G() const { return E / (2.0 * (1.0 + nu)); }
};

}  // namespace tmdfe::fem
