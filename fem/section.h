#pragma once
/// \file Beam cross-section properties and the section library.
///
/// Local beam axes: x along the member, z along the section's height h (the member's `up`
/// vector projected normal to x), y = z × x along the width b. Iy bends about local y
/// (deflection in z), Iz about local z (deflection in y).
namespace tmdfe::fem {

struct SectionProperties {
  double A = 0.0;    ///< area (m²)
  double Iy = 0.0;   ///< second moment about local y (m⁴)
  double Iz = 0.0;   ///< second moment about local z (m⁴)
  double J = 0.0;    ///< St Venant torsion constant (m⁴)
  double Asy = 0.0;  ///< shear area for shear force along local y, κ_y A (m²); 0 = rigid in shear
  double Asz = 0.0;  ///< shear area for shear force along local z, κ_z A (m²); 0 = rigid in shear
};

/// Solid rectangle b (along y) × h (along z). Cowper (1966): κ = 10(1+ν)/(12+11ν);
/// torsion J by Roark's series approximation (within 0.5 % of the exact series).
SectionProperties rectangle_section(double b, double h, double nu);
/// Solid circle of diameter d. Cowper: κ = 6(1+ν)/(7+6ν); J = π d⁴/32.
SectionProperties circle_section(double d, double nu);
/// Circular tube, outer diameter d, wall t. Cowper's hollow-circle κ (m = r_i/r_o).
SectionProperties tube_section(double d, double t, double nu);
/// Rectangular hollow section b × h, uniform wall t. Cowper's thin-walled box κ;
/// J by Bredt's thin-wall formula on the wall midline.
SectionProperties rect_hollow_section(double b, double h, double t, double nu);
/// Doubly symmetric I-section: flange width b, overall height h (along z), web thickness tw,
/// flange thickness tf. Shear area along z = web h·tw (Cowper's thin-flange limit), along y
/// = (5/6)·2·b·tf; J = (2 b tf³ + (h − 2tf) tw³)/3.
SectionProperties i_section(double b, double h, double tw, double tf, double nu);

}  // namespace tmdfe::fem
