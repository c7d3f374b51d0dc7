// Frames of the math core: the fixed world <-> SH-frame map of docs/conventions.md, and the
// validated rotation that carries a kernel from its canonical frame (+z centre, +x major axis)
// into the SH frame.
#pragma once

#include "sh/vec3.h"

namespace isd::sh {

// World (glTF, +Y up) direction -> SH frame: s = (-d.z, -d.x, d.y), a proper rotation (det +1).
// theta = acos(d.y) = pi v and phi = pi - 2 pi u on the equirect map. The only place this is done.
inline Vec3 toShFrame(Vec3 d) { return {-d.z, -d.x, d.y}; }
inline Vec3 fromShFrame(Vec3 s) { return {-s.y, s.z, -s.x}; }

// Equirect (u, v) of docs/conventions.md -> unit SH-frame direction, and back.
Vec3 shDirectionFromEquirect(double u, double v);

// A rotation given by its columns: R e_x = major, R e_y = minor, R e_z = centre (all in the SH
// frame). Build with makeRotation, which rejects anything that is not a proper rotation.
struct Rotation {
  Vec3 major, minor, centre;
  Vec3 apply(Vec3 local) const { return local.x * major + local.y * minor + local.z * centre; }
  Vec3 applyInverse(Vec3 v) const { return {dot(major, v), dot(minor, v), dot(centre, v)}; }
};

// Tolerance on |R^T R - I| entries and |det - 1| accepted as rounding of a rotation: input comes
// from float G-buffers, so 1e-5 is generous for float and still rejects a 0.1 degree shear.
constexpr double kRotationTolerance = 1e-5;

// Throws isd::Error(kUsage) naming the problem for NaN/Inf entries, non-orthonormal columns or a
// reflection (det -1); otherwise returns the rotation with columns re-orthonormalised.
Rotation makeRotation(Vec3 major, Vec3 minor, Vec3 centre);

// A rotation with R e_z = centre and R e_x along the projection of `major_hint` (need not be unit
// or orthogonal to centre; throws if it is parallel to centre or anything is non-finite).
Rotation rotationFromCentreAndMajor(Vec3 centre, Vec3 major_hint);

}  // namespace isd::sh
