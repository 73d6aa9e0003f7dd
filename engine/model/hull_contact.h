// Contact between ice spheres and the kinematic hull's triangles: the three patterns of
// seed Fig. 4 (sphere-face, sphere-edge, sphere-vertex) found by vector projection.
//
// A sphere has one contact with the hull: at the closest point of the hull's surface, with
// the overlap r - s, s the signed distance of the centre to the surface (negative inside).
// The closest point is the nearest of every triangle's closest point (Fig. 4's face, edge or
// vertex), and the side is told by the feature's angle-weighted pseudonormal (Baerentzen and
// Aanaes 2005, IEEE TVCG 11:243), exact for a closed mesh. The distance to a surface does not
// depend on how the surface is cut into triangles and is continuous as the sphere moves, so
// the contact's stored energy 1/2 K_wall overlap^2 is a potential: no contact appears deep or
// vanishes loaded when the closest feature changes (issue 17). On a convex hull, as every
// generated hull is, this is the exact sphere-solid contact. In a concave crease a sphere
// touching both faces feels the nearer one only, so it sinks a little further into the crease
// than two contacts would let it.
//
// Crushing (wall.crushing_strength = sigma_c > 0). Ice pressed against a structure crushes at
// the contact: the pressure there cannot pass its crushing strength. A sphere's contact with
// the hull then carries at most sigma_c A(delta), A the area of the sphere cut by the hull's
// surface at overlap delta, pi (2 r delta - delta^2) (pi r^2 past the centre). Past it the
// overlap crushes the sphere: its crushed depth delta_c grows so that K_wall (delta - delta_c)
// is that force, and the work sigma_c A d(delta_c) is dissipated. The spring of eq. [3] acts on
// the elastic part delta - delta_c only, so a crushed sphere unloads elastically and touches
// again where its crushed face is (the crushed ice is gone: delta_c never shrinks). A sphere is
// crushed at most to its centre (delta_c <= r); past that its contact is elastic. delta_c is
// one depth with no direction: a sphere crushed at the stem meets every face of the hull as
// the smaller sphere from then on (a crushed face that turns or slides along the hull is not
// followed). Why: a sphere the hull meets at speed v is stopped by the stiff spring within a
// fraction of its period, with a force v sqrt(K_wall m), set by the contact's stiffness; a
// crushing edge's force is set by a property of the ice and grows with the crushed area, as at
// a real bow. Measured (README, "Why no cusps" and "Local loads"): it bounds the small-area
// pressures at the same mean resistance, but at 5 knots the edge's bonds still fail at once.
#pragma once
#include <vector>

#include "core/mat3.h"
#include "core/params.h"
#include "core/state.h"
#include "geometry/mesh.h"

namespace icedem {

// Where on a triangle the closest point to a sphere centre lies.
enum class Feature : uint8_t { kFace, kVertexA, kVertexB, kVertexC, kEdgeAB, kEdgeBC, kEdgeCA };

// Closest point of triangle (a, b, c) to point q by projection onto the edges' Voronoi
// regions (Ericson, Real-Time Collision Detection, 5.1.5). Returns the feature.
Feature closest_point_triangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c,
                               Vec3* out);

// The hull in its own frame, with the pseudonormals that tell the side of a closest point.
struct HullGeometry {
  TriMesh mesh;              // ship frame (m)
  std::vector<Vec3> normal;  // outward unit normal per triangle
  std::vector<double> area;  // m^2 per triangle
  std::vector<Vec3>
      edge_normal;  // sum of the two faces' normals, edge k of t: [3 t + k] (k: ab, bc, ca)
  std::vector<Vec3> vertex_normal;   // angle-weighted sum of the faces' normals, per vertex
  std::vector<Vec3> tri_lo, tri_hi;  // bounding box of each triangle (m)
  Vec3 lo, hi;                       // bounding box (m)
  double cell = 1;                   // m, grid cell
  int dims[3] = {1, 1, 1};
  std::vector<int32_t> cell_start, cell_tris;  // CSR: triangles overlapping each cell
};

// Builds adjacency and a uniform grid of cell size >= `cell` (m).
HullGeometry make_hull_geometry(const TriMesh& mesh, double cell);

// The ship's pose and motion at one instant.
struct ShipPose {
  Vec3 position;       // world position of the ship origin (m)
  Mat3 rot;            // ship frame to world; about z alone for a kinematic hull
  double heading = 0;  // rad, the yaw of `rot` (attitude(rot).yaw)
  Vec3 velocity;       // m/s of the origin
  Vec3 omega;          // rad/s, world: the hull's angular velocity
};

// True when world point q lies inside the closed hull at `pose` (parity of the crossings of
// a vertical ray with the triangles).
bool inside_hull(const HullGeometry& H, const ShipPose& pose, const Vec3& q);

// Removes the particles whose centre is inside the hull or nearer to it than their radius,
// and the bonds that touch them; the rest keep their order. Returns how many were removed.
int remove_particles_in_hull(Particles& P, Bonds& B, const HullGeometry& H, const ShipPose& pose);

// The skin: each sphere's list of the hull's triangles near it, as a neighbour list is for
// the pairs. A search of the grid with the reach r + skin (skin = r / 4) lists every triangle
// nearer than the reach to the sphere's centre q0 (in the ship's frame, where the surface is
// fixed). While the centre q stays within the skin of q0, every triangle nearer than r to q
// was nearer than the reach to q0, so it is on the list: the step then probes the listed
// triangles only, and a sphere with an empty list none. The closest point, its triangle and
// the force are those of a search of every sphere at every step, bit for bit (tests): the same
// candidates are probed, less some farther than r, which cannot be the nearest within r. A
// sphere with more than kHullNear triangles within the reach (near a vertex of many thin
// triangles) is searched within r at every step, as before the skin, until it has moved the
// skin.
constexpr int kHullNear = 8;
constexpr uint8_t kHullNoList = 255;    // near_count: not searched yet, or renumbered
constexpr uint8_t kHullOverflow = 254;  // near_count: more than kHullNear triangles near
// force, moment, tri and fn hold the step's contact where count is 1, and stale values
// elsewhere (they are not cleared: most spheres do not touch).
struct HullContactScratch {
  std::vector<Vec3> force;          // on the hull from each particle, world (N)    n
  std::vector<Vec3> moment;         // moment of that force about the ship origin, world (N m) n
  std::vector<uint8_t> count;       // 1 if the particle touches the hull, else 0   n
  std::vector<int32_t> tri;         // triangle holding the contact point           n
  std::vector<float> fn;            // normal force of the contact (N)              n
  std::vector<Vec3> searched_at;    // ship-frame centre at the last search of the grid (m) n
  std::vector<uint8_t> near_count;  // triangles listed, or kHullNoList / kHullOverflow  n
  std::vector<int32_t> near;        // the listed triangles, kHullNear a sphere     kHullNear n

  // Sizes every array to n spheres, no contact, nothing proved: each is searched next step.
  void reset(int n);
};

struct HullStepResult {
  double work = 0;           // J done by the hull on the ice this step
  double dissipated = 0;     // J lost to wall damping and friction
  double elastic = 0;        // J stored in wall springs
  double particle_work = 0;  // J this step: work of the contact forces on the spheres
  double crushing = 0;       // J crushed off the spheres this step (part of `dissipated`)
  int searched = 0;          // spheres whose nearby triangles were searched in the grid
  double friction = 0;       // J lost to wall friction this step (part of `dissipated`)
};

// Adds hull contact forces to P.force / P.torque and records each particle's load on the
// hull in `s`. Thread-parallel over particles; each thread writes only its particles.
// `only`: the spheres to look at (every one by default; with sleeping ice the awake ones).
// The others lie outside the hull's zone (sim/sleep.h), so none touches the hull, and their
// counts in `s` stay 0. `s` holds the skin's record of each sphere by index: reset it
// (HullContactScratch::reset) whenever the spheres are added, removed, renumbered or resized,
// or the hull's mesh changes. A sphere moved by any distance between calls needs no reset.
HullStepResult hull_contact_forces(Particles& P, const HullGeometry& H, const ShipPose& pose,
                                   const WallParams& wp, bool clamp_normal, double dt,
                                   HullContactScratch& s, SphereSet only = {});

}  // namespace icedem
