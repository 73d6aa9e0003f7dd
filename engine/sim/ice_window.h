// The moving window (issue 14 item 1; window.enabled): level ice that goes on, at a cost that
// does not grow with the distance travelled.
//
// The cover is one period of the scene's packing, made periodic along x with the period
// ice.length (geometry/ice_cover.h IceTile). Whenever the waterline stem comes nearer than
// window.ahead to the front of the cover, strips of window.strip metres of the periodic
// cover are appended there: copies of the tile's spheres, at the tile's positions, which are
// the solid plate's floating equilibrium (build_ice_cover), at rest, and bonded to the
// front's spheres by the tile's own pairs, so the seam is the packing's interior. The far
// resisting band moves with the front: the new strip's last band of spheres is held, and the
// spheres that were held there are released as free ice (their tethers' energy booked as
// dissipated, as where the hull reaches the band). At the same time every sphere further
// than window.astern behind the waterline stern is removed, with its bonds: the pieces that
// have left the hull, and the level ice beside and behind them.
//
// What that costs the books: the removed spheres carry their kinetic, potential and elastic
// energy out of the window, and the new ones bring their potential energy in. The
// simulation books the difference of the stored energy over the shift as
// Energy::window_exchange, so the balance stays closed across it.
//
// The shift runs at the end of Simulation::step, after the step's forces and books, once
// per strip of travel (every 2 s at 5 knots with 5 m strips). It is the one place a step can
// allocate: the spheres' and bonds' arrays grow to exactly the window's largest count and keep
// that room, the pair list is rebuilt, and a shift's own lists are made. The steps between
// shifts allocate nothing.
//
// A straight track only (the scene refuses a turning one): the window moves along x.
#pragma once
#include <cstdint>
#include <vector>

#include "core/state.h"
#include "geometry/ice_cover.h"

namespace icedem {

// What the window has done (summary.json "window").
struct WindowState {
  double front = 0;  // m, cover coordinate of the front: copy 0 ends at the period
  int shifts = 0;    // times the window moved
  long long spheres_added = 0, spheres_removed = 0;
  long long bonds_added = 0, bonds_removed = 0;
  long long band_released = 0;  // far-band spheres let go as the front moved on
  double exchange = 0;          // J, stored energy brought in less carried out, cumulative
};

// Copy number of sphere i of the window (its tile sphere's copy; anchors never move).
int window_copy(const IceTile& T, const Particles& P, int i);

// New indices for the spheres at or ahead of x = cut (m, world): new_index[k] = -1 for the
// removed ones. Returns how many stay.
int keep_ahead_of(const Particles& P, double cut, std::vector<int32_t>& new_index);

// Appends the cover's spheres whose cover coordinate lies in [w.front, front), with the
// bonds the tile's pairs give them to each other and to the spheres already there, and sets
// w.front = front. New spheres within the band of the new front, or of a side, are held by
// the boundary when `boundary`; the held spheres no longer within the new front's band (and
// not of a side) are listed in `leave`, for the caller to release. Returns the spheres added.
int grow_front(const IceTile& T, WindowState& w, Particles& P, Bonds& B, double front,
               bool boundary, std::vector<int32_t>& leave);

}  // namespace icedem
