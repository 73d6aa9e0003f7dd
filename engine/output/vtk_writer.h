// VTK XML output for ParaView: one PolyData file (.vtp, ASCII) per kind and output time,
// and one .pvd collection per kind that ties the times together.
//
//   DIR/particles_NNNNNN.vtp  points = particle centres, one vertex cell per particle;
//                             point data radius (m), velocity (m/s, 3 comp.), damage,
//                             broken (bonds of the particle that broke), stress
//   DIR/bonds_NNNNNN.vtp      points = particle centres, one line cell per bond that is
//                             not broken; cell data damage, state (0 intact, 1 softening),
//                             bond (index into the bond arrays)
//   DIR/hull_NNNNNN.vtp       only when the view has triangles: 3 points per triangle,
//                             one polygon per triangle; cell data pressure (Pa)
//   DIR/particles.pvd, bonds.pvd, hull.pvd   collections listing every step's file and time
//
// Every file is written under a temporary name and renamed when complete, and the .pvd
// files are rewritten after each step, so a run that is killed leaves a readable series.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "view/state_view.h"

namespace icedem {

struct VtkError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class VtkSeries {
 public:
  // Creates `dir` (and parents) if needed. Throws VtkError when it cannot.
  explicit VtkSeries(std::string dir);
  ~VtkSeries();  // calls finish(), swallowing errors
  VtkSeries(const VtkSeries&) = delete;
  VtkSeries& operator=(const VtkSeries&) = delete;

  // Writes the step's files and updates the collections. `time` (s) is the step's time
  // in the .pvd. Null data pointers of the view are written as zeros. Throws VtkError.
  void write(const StateView& view, double time);
  // Rewrites the .pvd collections (already current after each write; idempotent).
  void finish();

  int steps() const { return static_cast<int>(times_.size()); }
  const std::string& dir() const { return dir_; }
  // Paths of the collections (the hull's exists only once a step had triangles).
  std::string particles_pvd() const;
  std::string bonds_pvd() const;
  std::string hull_pvd() const;

 private:
  std::string dir_;
  std::vector<double> times_;   // per step
  std::vector<bool> has_hull_;  // per step
  void write_collections();
};

// The single-step writers (used by VtkSeries; each writes `path` atomically).
void write_particles_vtp(const StateView& view, const std::string& path);
void write_bonds_vtp(const StateView& view, const std::string& path);
void write_hull_vtp(const StateView& view, const std::string& path);

}  // namespace icedem
