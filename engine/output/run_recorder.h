// What `icedem run` writes into its output folder: forces.csv, breaks.csv, energy.csv and
// summary.json. Files are written under a temporary name and renamed when complete, so no
// file is ever left half-written under its final name.
#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/energy_watch.h"
#include "analysis/stages.h"
#include "sim/checkpoint.h"
#include "sim/simulation.h"

namespace icedem {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One row of forces.csv: means over one output interval.
struct ForceRow {
  double t = 0;            // s, end of the interval
  Vec3 f_ship;             // N, ship frame
  double resistance = 0;   // N
  double yaw_moment = 0;   // N m
  double stem_travel = 0;  // m past the ice edge
  int bonds_intact = 0, bonds_broken = 0;
  // The resistance by component (N), each summing to `resistance` (HullLoad's).
  double resistance_by_region[kHullRegions] = {};
  double resistance_by_state[analysis::kIceStates] = {};
  ShipMotion motion;  // at the interval's end (not a mean): speed, heave and attitude
  double awake = 0;   // mean fraction of the spheres awake (sleeping ice, sim/sleep.h; 1 without)
  int spheres = 0;    // spheres in the cover at the interval's end (the moving window's vary)
};

// The three stages of a run (seed Fig. 6), planned from the ship's motion and the geometry
// before the run starts (analysis/stages.h): entering from first contact until the bow is
// in to full beam, steady until the stem comes within the far boundary's reach (the band
// held by the boundary plus 2 l_c, where a floating plate's response to the stem load has
// its first zero), leaving after that.
analysis::RunStages plan_stages(const Simulation& sim);
// The geometry plan_stages judges the stages by: L_bow, the cover's length and the far margin.
analysis::StageInput stage_input(const Simulation& sim);

// Young's modulus of the sheet (Pa): ice.youngs_modulus when the scene gives it (the bonds are
// calibrated to it); else the bonded simple cubic lattice's, whose cell of side d carries one
// bond of axial stiffness E_b A / d, so E = E_b A / d^2 = E_b pi lambda^2 / 4 (for hcp and
// random packings this is an estimate: `icedem lab` measures it).
double sheet_modulus(const Params& p);

class RunRecorder {
 public:
  // Creates `dir` if needed. Throws OutputError when it cannot be written. A fresh run
  // removes an earlier run's results from `dir`; a resumed one (`resuming`) keeps them until
  // finish() replaces them, so a resume that fails (a full disk) loses nothing.
  RunRecorder(const std::string& dir, const Simulation& sim, bool resuming = false);
  // A recorder destroyed before finish() (a failed write, a crash being unwound) removes its
  // temporary forces.csv.part and energy.csv.part: the checkpoint holds their rows.
  ~RunRecorder();
  // Returns true when the row's energy ledger is an event of the run's energy watch
  // (analysis/energy_watch.h), and then fills `event`.
  bool add_row(const ForceRow& row, const Energy& e, analysis::EnergyEvent* event = nullptr);
  const analysis::EnergyWatch& energy_watch() const { return watch_; }
  // Pressure statistics on the hull are taken over the steady stage only: call at every
  // step; it resets them when the steady stage begins and keeps them when it ends.
  void track_hull_loads(Simulation& sim);
  // Writes breaks.csv, hull_loads.csv, floes.csv and summary.json and renames every file
  // to its final name.
  void finish(const Simulation& sim, bool complete, const std::string& status, double wall_seconds,
              int threads, const std::string& scene_path);
  const std::vector<ForceRow>& rows() const { return rows_; }
  // After finish(): a line for the terminal when the run had no steady stage (why, what would
  // give one, and the mean while the stem was in the ice); empty otherwise.
  const std::string& stage_message() const { return stage_message_; }
  // Checkpoints: the rows so far and the hull-load statistics. restore() also writes the
  // restored rows again into forces.csv and energy.csv, exactly as they were first written.
  void save(ByteWriter& w) const;
  void restore(ByteReader& r);
  // An extra summary.json field, given as JSON text (the material's derivation).
  void note(const std::string& key, const std::string& json_text) {
    notes_.emplace_back(key, json_text);
  }
  // A checkpoint was written: its wall time (s) and size (bytes), for summary.json (this
  // session's checkpoints only: a resumed run counts its own).
  void book_checkpoint(double seconds, double bytes) {
    ++checkpoints_;
    checkpoint_seconds_ += seconds;
    checkpoint_bytes_ = bytes;
  }

 private:
  std::string dir_;
  FILE* forces_ = nullptr;
  FILE* energy_ = nullptr;
  bool finished_ = false;
  int lock_fd_ = -1;  // flock on DIR/.icedem.lock for the life of the run
  std::vector<ForceRow> rows_;
  std::vector<Energy> energies_;
  void emit(const ForceRow& row, const Energy& e);
  analysis::RunStages stages_;
  analysis::EnergyWatch watch_;
  std::vector<std::pair<std::string, std::string>> notes_;
  std::string stage_message_;
  int checkpoints_ = 0;
  double checkpoint_seconds_ = 0, checkpoint_bytes_ = 0;
  bool steady_started_ = false, steady_done_ = false;
  // A free hull's hull_loads.csv window in stem travel (m): from the planned steady stage's
  // start (L_bow, or L_wl when the plan is the whole-hull stage) to the far margin.
  double free_s0_ = 0, free_s1_ = 0;
  std::vector<double> tri_sum_, tri_peak_;  // Pa*steps and Pa over the steady stage
  long long tri_steps_ = 0;
  std::vector<analysis::PatchPeak> patch_peaks_;  // pressure-area peaks over the steady stage
  void check(FILE* f, const char* name);
  void write_hull_loads(const Simulation& sim, nlohmann::json& j);
  void write_floes(const Simulation& sim, nlohmann::json& j);
};

// Writes `text` to path atomically (temporary file, then rename). Throws OutputError.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace icedem
