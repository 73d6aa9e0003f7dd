// Hydrostatics of a closed hull mesh in any pose (issue 16): the part below a horizontal
// water plane, by clipping each triangle at the plane. Nothing is assumed of the hull but
// that it is closed with outward normals (mesh.h check_hull), so any hull floats.
//
// The submerged solid is bounded by the clipped triangles and by the cap where the plane cuts
// the hull. Its volume and centre are sums of signed tetrahedra from a point on the plane;
// the cap's tetrahedra from that point have no height, so the cap is never built. The cap's
// area and its moments follow from the clipped triangles alone: for any field F with zero
// divergence the flux through the closed surface vanishes, so the cap's integral of f
// (F = f e_z, f independent of z) is minus the clipped triangles' integral of f n_z.
#pragma once
#include <vector>

#include "core/mat3.h"
#include "core/vec3.h"
#include "geometry/mesh.h"

namespace icedem {

struct Submerged {
  double volume = 0;  // m^3 below the plane
  Vec3 centre;        // m, world: the centre of buoyancy (the origin when volume is 0)
  // The water-plane section (the cap), world x, y:
  double area = 0;         // m^2
  double inertia_xx = 0;   // m^4, int (y - y_c)^2 dA: about the axis along x through the centroid
  double inertia_yy = 0;   // m^4, int (x - x_c)^2 dA: about the axis along y through the centroid
  double wetted_area = 0;  // m^2, hull surface below the plane
};

// The hull `mesh` (ship frame) placed by `rot` (ship to world) and `origin` (world position
// of the ship frame's origin), cut by the plane z = level. `scratch` holds the vertices in
// the world frame (each placed once, not once per triangle); it is resized only when its size
// differs from the mesh's vertex count, so a caller that keeps it allocates once.
Submerged submerged(const TriMesh& mesh, const Mat3& rot, const Vec3& origin, double level,
                    std::vector<Vec3>& scratch);
Submerged submerged(const TriMesh& mesh, const Mat3& rot, const Vec3& origin, double level);

// The upright draft at which the hull displaces `volume` m^3: the ship-frame z (m) of the
// water plane, which is the draft since the ship frame's origin is on the keel. Bisection
// to 1e-9 of the hull's depth. Throws MeshError if the whole hull displaces less (it cannot
// float at any draft) or volume is not positive.
double draft_for_volume(const TriMesh& mesh, double volume);

}  // namespace icedem
