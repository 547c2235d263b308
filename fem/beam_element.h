#pragma once
/// \file Two-node 3D Timoshenko beam (12 DOF: ux uy uz rx ry rz at node 1, then node 2).
#include "common/types.h"
#include "fem/material.h"
#include "fem/section.h"

namespace tmdfe::fem {

/// Rotation from global to the beam's local axes: rows are local x, y, z in global
/// coordinates. x = (x2 − x1)/L; z = `up` with its x-component removed, normalised; y = z × x.
/// Precondition (checked by the caller): L > 0 and `up` not parallel to the member.
Mat3 beam_frame(const Vec3& x1, const Vec3& x2, const Vec3& up);

/// Global 12×12 stiffness of a shear-deformable (Timoshenko) beam: Przemieniecki (1968)
/// §5.6 with Φ_y = 12 E Iz/(G Asy L²), Φ_z = 12 E Iy/(G Asz L²) (Φ = 0 when the shear area
/// is 0: Euler–Bernoulli). Linear in E for fixed ν (derivative = same function at unit E).
void beam_stiffness(const Vec3& x1, const Vec3& x2, const Vec3& up, const SectionProperties& s,
                    const Material& mat, Mat12& K);

/// Global 12×12 consistent mass with rotary inertia, Timoshenko shape functions
/// (Przemieniecki §11.6 / Friedman & Kosmatka 1993); torsional inertia ρ(Iy+Iz)L/3, /6.
/// Linear in ρ. Sums to the physical mass ρ A L in each translation.
void beam_mass(const Vec3& x1, const Vec3& x2, const Vec3& up, const SectionProperties& s,
               const Material& mat, Mat12& M);

}  // namespace tmdfe::fem
