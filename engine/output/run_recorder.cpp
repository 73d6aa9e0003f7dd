#include "output/run_recorder.h"
#include "sim/ice_window.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "analysis/floes.h"
#include "geometry/mesh.h"
#include "ship/free_hull.h"

namespace icedem {
namespace fs = std::filesystem;
using nlohmann::json;

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".part";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw OutputError(path + ": cannot write: " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw OutputError(path + ": write failed: " + std::strerror(err));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw OutputError(path + ": cannot rename into place: " + ec.message());
}

double sheet_modulus(const Params& p) {
  if (p.ice.youngs_modulus > 0) return p.ice.youngs_modulus;  // calibrated to it
  return p.bond.modulus * kPi * p.bond.radius_ratio * p.bond.radius_ratio / 4;
}

analysis::StageInput stage_input(const Simulation& sim) {
  const Params& p = sim.params();
  analysis::StageInput in;
  in.bow_length_m = sim.bow_length();
  in.ice_length_m = sim.ice_length();
  const double lc = analysis::characteristic_length_m(
      sheet_modulus(p), p.ice.thickness, 0.3, p.water.density, std::max(p.run.gravity, 1e-9));
  in.far_margin_m = std::max(p.boundary.width, sim.particle_diameter()) + 2 * lc;
  in.hull_length_m = sim.waterline_length();
  return in;
}

analysis::RunStages plan_stages(const Simulation& sim) {
  const Params& p = sim.params();
  const double duration = p.run.duration;
  std::vector<double> t(2001);
  for (size_t k = 0; k < t.size(); ++k)
    t[k] = duration * static_cast<double>(k) / static_cast<double>(t.size() - 1);
  const analysis::StageInput in = stage_input(sim);
  if (!p.ship.enabled || p.ship.speed <= 0) {
    analysis::RunStages s;
    s.steady = {0, duration, false};
    s.reason = "no moving hull: the whole run is taken as steady";
    return s;
  }
  return analysis::find_stages(
      t, [&](double time) { return sim.stem_travel(time); }, in);
}

RunRecorder::RunRecorder(const std::string& dir, const Simulation& sim, bool resuming)
    : dir_(dir),
      stages_(plan_stages(sim)),
      watch_(analysis::energy_watch_floor(sim.params(), sim.particle_diameter())) {
  if (sim.free_hull()) {
    const analysis::StageInput in = stage_input(sim);
    free_s0_ = stages_.steady_is_whole_hull ? in.hull_length_m : in.bow_length_m;
    free_s1_ = in.ice_length_m - in.far_margin_m;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw OutputError(dir + ": cannot create the output folder: " + ec.message());
  // One run per folder: a second run writing here would rename the first one's files.
  lock_fd_ = ::open((fs::path(dir) / ".icedem.lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (lock_fd_ < 0 || ::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0)
    throw OutputError(dir + ": another icedem run is writing to this folder");
  // Old results of an earlier run in this folder would mix with ours: remove them first.
  if (!resuming)
    for (const char* name : {"forces.csv", "breaks.csv", "energy.csv", "summary.json",
                             "hull_loads.csv", "floes.csv", "report.html"})
      fs::remove(fs::path(dir) / name, ec);
  forces_ = std::fopen((fs::path(dir) / "forces.csv.part").c_str(), "wb");
  if (!forces_)
    throw OutputError(dir + ": cannot write in the output folder: " + std::strerror(errno));
  energy_ = std::fopen((fs::path(dir) / "energy.csv.part").c_str(), "wb");
  if (!energy_)
    throw OutputError(dir + ": cannot write in the output folder: " + std::strerror(errno));
  std::string header = "t,fx,fy,fz,resistance,yaw_moment,stem_travel,bonds_intact,bonds_broken";
  for (const char* name : kHullRegionNames) header += std::string(",resistance_") + name;
  for (const char* name : analysis::kIceStateNames) header += std::string(",resistance_") + name;
  header += ",ship_speed,heave,roll,pitch,yaw,awake,spheres";
  std::fprintf(forces_, "%s\n", header.c_str());
  std::fprintf(energy_,
               "t,kinetic,bond_elastic,contact_elastic,wall_elastic,boundary_elastic,gravity,"
               "buoyancy,hull_work,"
               "dissipated,window_exchange,"
               "balance_error");
  for (int k = 0; k < kLossKinds; ++k) std::fprintf(energy_, ",%s", loss_key(k).c_str());
  std::fputc('\n', energy_);
  check(forces_, "forces.csv");
}

RunRecorder::~RunRecorder() {
  if (forces_) std::fclose(forces_);
  if (energy_) std::fclose(energy_);
  if (!finished_) {
    std::error_code ec;
    for (const char* name : {"forces.csv.part", "energy.csv.part"})
      fs::remove(fs::path(dir_) / name, ec);
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void RunRecorder::check(FILE* f, const char* name) {
  if (std::ferror(f))
    throw OutputError(dir_ + "/" + name + ": write failed: " + std::strerror(errno));
}

bool RunRecorder::add_row(const ForceRow& r, const Energy& e, analysis::EnergyEvent* event) {
  rows_.push_back(r);
  energies_.push_back(e);
  emit(r, e);
  return watch_.add(r.t, e, event);
}

void RunRecorder::save(ByteWriter& w) const {
  w.vec(rows_);
  w.vec(energies_);
  w.pod(steady_started_), w.pod(steady_done_);
  w.vec(tri_sum_), w.vec(tri_peak_);
  w.pod(tri_steps_);
  w.vec(patch_peaks_);
}

void RunRecorder::restore(ByteReader& rd) {
  rd.vec(rows_);
  rd.vec(energies_);
  steady_started_ = rd.pod<bool>();
  steady_done_ = rd.pod<bool>();
  rd.vec(tri_sum_), rd.vec(tri_peak_);
  tri_steps_ = rd.pod<long long>();
  rd.vec(patch_peaks_);
  if (rows_.size() != energies_.size()) throw CheckpointError("checkpoint rows are damaged");
  for (size_t k = 0; k < rows_.size(); ++k) {
    emit(rows_[k], energies_[k]);
    watch_.add(rows_[k].t, energies_[k]);  // the watch's events, as they were found
  }
}

void RunRecorder::emit(const ForceRow& r, const Energy& e) {
  std::fprintf(forces_, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.6f,%d,%d", r.t, r.f_ship.x, r.f_ship.y,
               r.f_ship.z, r.resistance, r.yaw_moment, r.stem_travel, r.bonds_intact,
               r.bonds_broken);
  for (double v : r.resistance_by_region) std::fprintf(forces_, ",%.9g", v);
  for (double v : r.resistance_by_state) std::fprintf(forces_, ",%.9g", v);
  std::fprintf(forces_, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.6f,%d", r.motion.speed, r.motion.heave,
               r.motion.roll, r.motion.pitch, r.motion.yaw, r.awake, r.spheres);
  std::fputc('\n', forces_);
  std::fprintf(energy_, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", r.t,
               e.kinetic, e.bond_elastic, e.contact_elastic, e.wall_elastic, e.boundary_elastic,
               e.gravity, e.buoyancy, e.hull_work, e.dissipated, e.window_exchange, e.balance());
  for (double v : e.dissipated_by) std::fprintf(energy_, ",%.9g", v);
  std::fputc('\n', energy_);
  check(forces_, "forces.csv");
  check(energy_, "energy.csv");
}

void RunRecorder::track_hull_loads(Simulation& sim) {
  if (!sim.params().ship.enabled || steady_done_) return;
  // A kinematic hull's window is its planned steady stage in time; a free hull's follows the
  // travel it makes, since its speed is its own.
  bool start = false, stop = false;
  if (sim.free_hull()) {
    const double s = sim.stem_travel_now();
    start = s >= free_s0_, stop = s >= free_s1_;
  } else {
    if (stages_.steady.empty) return;
    start = sim.time() >= stages_.steady.t0_s, stop = sim.time() >= stages_.steady.t1_s;
  }
  if (!steady_started_ && start) {
    sim.reset_triangle_stats();
    steady_started_ = true;
  }
  if (steady_started_ && stop) {
    tri_sum_ = sim.triangle_pressure_sum();
    tri_peak_ = sim.triangle_pressure_peak();
    tri_steps_ = sim.triangle_stat_steps();
    patch_peaks_ = sim.pressure_area().peaks();
    steady_done_ = true;
  }
}

namespace {

// summary.json's pressure_area: per patch size, the largest mean pressure any patch carried
// over the window of hull_loads.csv (the steady stage), where and when; and the design curves
// it can be set beside. null without a window.
nlohmann::json pressure_area_json(const analysis::PressureArea& pa,
                                  const std::vector<analysis::PatchPeak>& peaks, bool any) {
  if (!any || static_cast<int>(peaks.size()) != pa.levels()) return nullptr;
  nlohmann::json levels = nlohmann::json::array();
  for (int k = 0; k < pa.levels(); ++k) {
    const analysis::PatchPeak& p = peaks[static_cast<size_t>(k)];
    levels.push_back({{"cell_side_m", pa.side(k)},
                      {"patches", pa.patches(k)},
                      {"full_patches", pa.full_patches(k)},
                      {"median_patch_area_m2", pa.median_area(k)},
                      {"peak_pressure_pa", p.pressure},
                      {"peak_patch_area_m2", p.area},
                      {"peak_force_n", p.pressure * p.area},
                      {"peak_time_s", p.time >= 0 ? nlohmann::json(p.time) : nlohmann::json()},
                      {"peak_centre_m", {p.centre.x, p.centre.y, p.centre.z}}});
  }
  nlohmann::json refs = nlohmann::json::array();
  for (const auto& r : analysis::pressure_area_references())
    refs.push_back(
        {{"name", r.name}, {"c_pa", r.c_pa}, {"exponent", r.exponent}, {"source", r.source}});
  return {{"window", "steady stage (as hull_loads.csv)"},
          {"patches",
           "cells of a cubic grid in the ship frame; a patch is the hull surface in one cell, "
           "its area the hull's area in it; a level's peak is taken over its full patches, of "
           "at least half the cell's face"},
          {"levels", levels},
          {"references", refs}};
}

}  // namespace

void RunRecorder::write_hull_loads(const Simulation& sim, nlohmann::json& j) {
  if (!sim.params().ship.enabled) return;
  if (steady_started_ && !steady_done_) {
    tri_sum_ = sim.triangle_pressure_sum();
    tri_peak_ = sim.triangle_pressure_peak();
    tri_steps_ = sim.triangle_stat_steps();
    patch_peaks_ = sim.pressure_area().peaks();
  }
  const TriMesh& m = sim.hull_mesh();
  std::string out = "triangle,cx,cy,cz,nx,ny,nz,area,mean_pressure,peak_pressure\n";
  double port = 0, starboard = 0;  // mean normal force on each side over the steady stage (N)
  char buf[256];
  for (int k = 0; k < m.size(); ++k) {
    const auto& tri = m.tris[k];
    const Vec3 c = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
    const Vec3 n = triangle_normal(m, k);
    const double area = sim.triangle_area()[k];
    const double mean = tri_steps_ > 0 ? tri_sum_[k] / static_cast<double>(tri_steps_) : 0.0;
    const double peak = tri_steps_ > 0 ? tri_peak_[k] : 0.0;
    (c.y >= 0 ? port : starboard) += mean * area;
    std::snprintf(buf, sizeof buf, "%d,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.6g,%.6g,%.6g\n", k, c.x, c.y,
                  c.z, n.x, n.y, n.z, area, mean, peak);
    out += buf;
  }
  write_file_atomic((fs::path(dir_) / "hull_loads.csv").string(), out);
  j["hull_load_steps"] = tri_steps_;
  j["pressure_area"] = pressure_area_json(sim.pressure_area(), patch_peaks_, tri_steps_ > 0);
  j["port_normal_force_mean"] = port;
  j["starboard_normal_force_mean"] = starboard;
  if (!stages_.steady.empty && !rows_.empty()) {
    std::vector<double> t, yaw;
    for (const auto& r : rows_) t.push_back(r.t), yaw.push_back(r.yaw_moment);
    j["mean_yaw_moment"] = analysis::window_stats(t, yaw, stages_.steady).mean;
  }
}

void RunRecorder::write_floes(const Simulation& sim, nlohmann::json& j) {
  const Bonds& B = sim.bonds();
  const Particles& P = sim.particles();
  std::vector<uint8_t> intact(B.size());
  for (int b = 0; b < B.size(); ++b) intact[b] = B.state[b] != kBroken;
  const analysis::Components c = analysis::connected_components(P.size(), B.i, B.j, intact);
  const auto pieces =
      analysis::measure_pieces(c, P.pos, P.radius, sim.layers(), sim.ship_heading(sim.time()));
  std::string out = "piece,particles,area_m2,size_m,cx,cy,extent_x_m,extent_y_m,extent_track_m\n";
  char buf[200];
  for (size_t k = 0; k < pieces.size(); ++k) {
    const auto& q = pieces[k];
    std::snprintf(buf, sizeof buf, "%zu,%zu,%.5g,%.5g,%.4f,%.4f,%.4f,%.4f,%.4f\n", k, q.count,
                  q.area_m2, q.size_m, q.centroid_m.x, q.centroid_m.y, q.extent_x_m, q.extent_y_m,
                  q.extent_track_m);
    out += buf;
  }
  write_file_atomic((fs::path(dir_) / "floes.csv").string(), out);
  const analysis::BreakingLength bl = analysis::typical_breaking_length(pieces);
  const Params& p = sim.params();
  const double lc = analysis::characteristic_length_m(
      sheet_modulus(p), p.ice.thickness, 0.3, p.water.density, std::max(p.run.gravity, 1e-9));
  j["pieces"] = pieces.size();
  j["breaking_length"] = bl.pieces_used > 0 ? json(bl.median_m) : json(nullptr);
  j["breaking_pieces"] = bl.pieces_used;
  j["sheet_modulus"] = sheet_modulus(p);
  j["characteristic_length"] = lc;
  j["breaking_length_over_lc"] = bl.pieces_used > 0 ? json(bl.median_m / lc) : json(nullptr);
  // The same pieces' median length along the track (the heading at the end of the run), and
  // the closed form for an edge-loaded floating beam (floes.h): the two a breaking length is
  // held against.
  j["breaking_length_along_track"] = bl.pieces_used > 0 ? json(bl.median_track_m) : json(nullptr);
  j["breaking_length_along_track_over_lc"] =
      bl.pieces_used > 0 ? json(bl.median_track_m / lc) : json(nullptr);
  j["hetenyi_breaking_length"] = analysis::hetenyi_breaking_length_m(lc);
}

void RunRecorder::finish(const Simulation& sim, bool complete, const std::string& status,
                         double wall, int threads, const std::string& scene_path) {
  if (std::fflush(forces_) != 0)
    throw OutputError(dir_ + "/forces.csv: write failed: " + std::strerror(errno));
  if (std::fflush(energy_) != 0)
    throw OutputError(dir_ + "/energy.csv: write failed: " + std::strerror(errno));
  std::fclose(forces_);
  std::fclose(energy_);
  forces_ = energy_ = nullptr;

  std::string breaks = "t,x,y,z,bond,mode\n";
  char buf[160];
  for (const auto& b : sim.breaks()) {
    std::snprintf(buf, sizeof buf, "%.6f,%.4f,%.4f,%.4f,%d,%s\n", b.time, b.position.x,
                  b.position.y, b.position.z, b.bond, b.mode == kTensile ? "tensile" : "shear");
    breaks += buf;
  }
  write_file_atomic((fs::path(dir_) / "breaks.csv").string(), breaks);

  // A free hull's stages follow from the travel it made, not from ship.speed.
  if (sim.free_hull() && rows_.size() >= 2) {
    std::vector<double> tt, ss;
    for (const auto& r : rows_) tt.push_back(r.t), ss.push_back(r.stem_travel);
    stages_ = analysis::find_stages(tt, ss, stage_input(sim));
  }
  const analysis::RunStages& st = stages_;
  std::vector<double> t, res;
  for (const auto& r : rows_) t.push_back(r.t), res.push_back(r.resistance);
  const analysis::WindowStats w =
      st.steady.empty ? analysis::WindowStats{} : analysis::window_stats(t, res, st.steady);
  json j;
  j["complete"] = complete;
  j["status"] = status;
  j["scene"] = scene_path;
  j["t_end"] = sim.time();
  if (!st.steady.empty && w.count > 0) {
    j["mean_resistance"] = w.mean;
    j["max_resistance"] = w.max;
    j["std_resistance"] = w.stddev;
  } else {
    j["mean_resistance"] = nullptr;
    j["max_resistance"] = nullptr;
    j["std_resistance"] = nullptr;
  }
  j["steady_samples"] = w.count;
  // The ship's speed over the steady stage: a free hull makes its own (issue 16).
  {
    std::vector<double> v;
    for (const auto& r : rows_) v.push_back(r.motion.speed);
    j["mean_speed"] = !st.steady.empty && w.count > 0
                          ? json(analysis::window_stats(t, v, st.steady).mean)
                          : json(nullptr);
  }
  j["ship_motion"] = sim.params().ship.enabled ? json(sim.params().ship.motion) : json(nullptr);
  if (const HullBody* b = sim.hull_body()) {
    const HullBodyState& hs = *sim.hull_body_state();
    j["ship_body"] = {
        {"mass_kg", b->mass},
        {"centre_of_gravity_m", {b->cg.x, b->cg.y, b->cg.z}},
        {"equilibrium_draft_m", b->equilibrium_draft},
        {"waterplane_area_m2", b->waterplane_area},
        {"gm_transverse_m", b->gm_transverse},
        {"gm_longitudinal_m", b->gm_longitudinal},
        {"inertia_kg_m2", {b->inertia.x, b->inertia.y, b->inertia.z}},
        {"added_mass_kg", {b->added_mass.x, b->added_mass.y, b->added_mass.z}},
        {"added_inertia_kg_m2", {b->added_inertia.x, b->added_inertia.y, b->added_inertia.z}},
        {"thrust_mode", thrust_mode_name(b->thrust.mode)},
        {"bollard_pull_N",
         b->thrust.mode == Thrust::Mode::kPower ? json(b->thrust.bollard_pull) : json(nullptr)},
        {"thrust_at_end_N", hs.thrust},
        {"open_water_resistance_at_end_N", hs.open_water}};
  }
  // The resistance by component over the steady stage: two flat tables whose entries are
  // steady-stage means in N, each summing to mean_resistance (up to rounding).
  auto component_means = [&](auto column, const auto& names) {
    json out;
    for (size_t k = 0; k < names.size(); ++k) {
      std::vector<double> v;
      for (const auto& r : rows_) v.push_back(column(r)[k]);
      out[names[k]] = st.steady.empty || w.count == 0
                          ? json(nullptr)
                          : json(analysis::window_stats(t, v, st.steady).mean);
    }
    return out;
  };
  j["resistance_by_region"] =
      component_means([](const ForceRow& r) { return r.resistance_by_region; }, kHullRegionNames);
  j["resistance_by_ice_state"] = component_means(
      [](const ForceRow& r) { return r.resistance_by_state; }, analysis::kIceStateNames);
  // Where the hull's work goes over the steady stage, in W: the change of each cumulative
  // energy between the stage's first and last rows over their interval. The hull's power plus
  // the window's exchange equals the stored energy's rate plus the dissipation's (energy.h).
  {
    json pw = nullptr;
    size_t a = rows_.size(), b = rows_.size();
    for (size_t k = 0; k < rows_.size() && !st.steady.empty; ++k) {
      if (rows_[k].t < st.steady.t0_s || rows_[k].t > st.steady.t1_s) continue;
      if (a == rows_.size()) a = k;
      b = k;
    }
    if (a < rows_.size() && b > a && rows_[b].t > rows_[a].t) {
      const Energy &e0 = energies_[a], &e1 = energies_[b];
      const double inv = 1.0 / (rows_[b].t - rows_[a].t);
      pw = json::object();
      pw["hull_work"] = (e1.hull_work - e0.hull_work) * inv;
      pw["stored"] = (e1.stored() - e0.stored()) * inv;
      pw["window_exchange"] = (e1.window_exchange - e0.window_exchange) * inv;
      pw["dissipated"] = (e1.dissipated - e0.dissipated) * inv;
      for (int k = 0; k < kLossKinds; ++k)
        pw[loss_key(k)] = (e1.dissipated_by[k] - e0.dissipated_by[k]) * inv;
    }
    j["steady_power_w"] = pw;
  }
  // While the stem is in the ice (from first contact until it has passed the far edge, or
  // the record's end): the mean a run without a steady stage can still give, labelled so.
  const Params& p = sim.params();
  std::string contact_text;
  {
    const double l_ice = sim.ice_length();
    double sum = 0, t0 = 0, t1 = 0;
    size_t count = 0;
    for (const auto& r : rows_) {
      if (r.stem_travel < 0 || r.stem_travel > l_ice) continue;
      if (count == 0) t0 = r.t;
      t1 = r.t, sum += r.resistance, ++count;
    }
    const bool any = p.ship.enabled && count > 0;
    j["contact_mean_resistance"] = any ? json(sum / static_cast<double>(count)) : json(nullptr);
    j["contact_window"] = any ? json({t0, t1}) : json(nullptr);
    if (any) {
      char line[160];
      std::snprintf(line, sizeof line,
                    "mean resistance while the stem is in the ice (contact_mean_resistance, "
                    "t = %.2f to %.2f s): %.1f kN",
                    t0, t1, sum / static_cast<double>(count) / 1e3);
      contact_text = line;
    }
  }
  if (st.steady.empty && p.ship.enabled && p.ship.speed > 0) {
    const analysis::StageInput in = stage_input(sim);
    const analysis::SteadyNeed need = analysis::steady_stage_need(
        in, -sim.stem_travel(0) / p.ship.speed, p.ship.speed, p.run.duration);
    // Rounded up, so that a scene given these figures does have its steady stage.
    // The moving window's ice goes on: only the duration can be short.
    const bool endless = !std::isfinite(need.ice_length_m);
    char length_text[64] = "";
    if (!endless)
      std::snprintf(length_text, sizeof length_text, "ice.length >= %.1f m and ",
                    std::ceil(need.ice_length_m * 10) / 10);
    char line[400];
    std::snprintf(line, sizeof line,
                  "no steady stage: %s; one of %.0f %% of the record needs %srun.duration >= "
                  "%.2f s (summary.json no_steady_stage)%s%s",
                  st.reason.c_str(), 100 * in.min_steady_fraction, length_text,
                  std::ceil(need.duration_s * 100) / 100, contact_text.empty() ? "" : "; ",
                  contact_text.c_str());
    stage_message_ = line;
    j["no_steady_stage"] = {
        {"reason", st.reason},
        {"needs_ice_length_m",
         endless ? json(nullptr) : json(std::ceil(need.ice_length_m * 10) / 10)},
        {"needs_duration_s", std::ceil(need.duration_s * 100) / 100},
        {"bow_length_m", in.bow_length_m},
        {"far_margin_m", in.far_margin_m},
        {"min_steady_fraction", in.min_steady_fraction}};
  } else {
    j["no_steady_stage"] = nullptr;
  }
  // What the steady stage is: the whole hull in the ice (Lindqvist's and Riska's steady
  // state) or only the bow; for the latter, what would give the whole-hull stage.
  j["steady_basis"] = st.steady.empty           ? json(nullptr)
                      : st.steady_is_whole_hull ? json("whole hull in ice")
                                                : json("bow in ice");
  j["whole_hull_needs"] = nullptr;
  if (!st.steady_is_whole_hull && p.ship.enabled && p.ship.speed > 0 &&
      sim.waterline_length() > 0) {
    analysis::StageInput whole = stage_input(sim);
    whole.bow_length_m = whole.hull_length_m;  // the stage starts when the stern is in
    const analysis::SteadyNeed need = analysis::steady_stage_need(
        whole, -sim.stem_travel(0) / p.ship.speed, p.ship.speed, p.run.duration);
    const bool endless = !std::isfinite(need.ice_length_m);  // the moving window
    const double l = std::ceil(need.ice_length_m * 10) / 10,
                 d = std::ceil(need.duration_s * 100) / 100;
    j["whole_hull_needs"] = {{"ice_length_m", endless ? json(nullptr) : json(l)},
                             {"duration_s", d},
                             {"waterline_length_m", sim.waterline_length()}};
    if (!st.steady.empty) {
      char length_text[64] = "";
      if (!endless) std::snprintf(length_text, sizeof length_text, "ice.length >= %.1f m and ", l);
      char line[300];
      std::snprintf(line, sizeof line,
                    "the steady stage is the bow in the ice only: the whole hull (%.1f m at the "
                    "water line) never was, which needs %srun.duration >= %.2f s (summary.json "
                    "whole_hull_needs)",
                    sim.waterline_length(), length_text, d);
      stage_message_ = line;
    }
  }
  auto window = [](const analysis::TimeWindow& tw) {
    return tw.empty ? json(nullptr) : json({tw.t0_s, tw.t1_s});
  };
  j["steady_window"] = st.steady.empty ? json({0.0, 0.0}) : json({st.steady.t0_s, st.steady.t1_s});
  j["stages"] = {{"entering", window(st.entering)},
                 {"whole_hull", window(st.whole_hull)},
                 {"steady", window(st.steady)},
                 {"leaving", window(st.leaving)}};
  if (!st.reason.empty()) j["stage_note"] = st.reason;
  write_hull_loads(sim, j);
  write_floes(sim, j);
  j["particles"] = sim.particles().size();
  j["bonds"] = sim.bonds_total();
  j["removed_at_start"] = sim.removed_at_start();
  // The moving window (sim/ice_window.h): what it added and removed; null without it.
  if (const WindowState* win = sim.window_state()) {
    const double margin = stage_input(sim).far_margin_m;
    j["window"] = {{"ahead_m", p.window.ahead},
                   {"far_margin_m", margin},
                   {"ahead_clears_far_margin", p.window.ahead >= margin},
                   {"astern_m", p.window.astern},
                   {"strip_m", p.window.strip},
                   {"front_x_m", p.ice.start_x + win->front},
                   {"shifts", win->shifts},
                   {"spheres_added", win->spheres_added},
                   {"spheres_removed", win->spheres_removed},
                   {"bonds_added", win->bonds_added},
                   {"bonds_removed", win->bonds_removed},
                   {"band_released", win->band_released},
                   {"exchange_j", win->exchange},
                   {"mean_spheres", sim.mean_spheres()}};
  } else {
    j["window"] = nullptr;
  }
  j["bonds_broken"] = sim.bonds_broken();
  // Crushing at the hull (wall.crushing_strength): the work it took, J; null without it.
  j["hull_crushing_work_j"] = sim.params().wall.crushing_strength > 0 && sim.params().ship.enabled
                                  ? nlohmann::json(sim.crushing_work())
                                  : nlohmann::json();
  j["boundary_released"] = sim.boundary_released();
  j["layers"] = sim.layers();
  j["particle_diameter"] = sim.particle_diameter();
  j["dt"] = sim.dt();
  j["requested_particle_diameter"] = sim.params().ice.particle_diameter;
  j["dt_limit"] = sim.step_limit().limit;
  j["dt_limit_bonds"] = sim.step_limit().bond_limit;
  j["dt_limit_contacts"] = sim.step_limit().contact_limit;
  // The drag's shielding by bonds (water.drag_shielding): c_ref, what an interior sphere's bonds
  // cover (model/water_model.h); null when off.
  j["drag_shield_reference"] = sim.drag_shield_reference() > 0
                                   ? nlohmann::json(sim.drag_shield_reference())
                                   : nlohmann::json();
  j["steps"] = sim.steps();
  j["wall_seconds"] = wall;
  j["threads"] = threads;
  j["particle_steps_per_second"] =
      wall > 0 ? sim.mean_spheres() * static_cast<double>(sim.steps()) / wall : 0.0;
  // Sleeping ice: whether it was on, and the mean fraction of the spheres awake per step.
  j["sleep"] = sim.sleeping_in_use();
  j["sleep_speed"] =
      sim.sleeping_in_use() ? json(sim.params().run.sleep_speed) : json(nullptr);  // m/s
  j["active_fraction"] = sim.mean_awake_fraction();
  json parts;
  for (int k = 0; k < static_cast<int>(Part::kCount); ++k)
    parts[part_name(static_cast<Part>(k))] = {{"seconds", sim.timers().seconds[k]},
                                              {"calls", sim.timers().calls[k]}};
  j["step_parts"] = parts;
  json events = json::array();
  for (const auto& ev : watch_.events()) {
    json parts_j;
    for (int k = 0; k <= kLedgerParts; ++k)
      parts_j[ledger_part_name(static_cast<LedgerPart>(k))] = ev.step_residual[k];
    events.push_back({{"t", ev.t_s},
                      {"size_j", ev.size_j},
                      {"threshold_j", ev.threshold_j},
                      {"part", ev.part},
                      {"part_step_residual_j", ev.part_j},
                      {"part_step_t", ev.part_t_s},
                      {"step_residuals_j", parts_j}});
  }
  for (const auto& [key, text] : notes_) j[key] = json::parse(text);
  j["checkpoints"] = {{"written", checkpoints_},
                      {"seconds", checkpoint_seconds_},
                      {"seconds_each", checkpoints_ > 0 ? checkpoint_seconds_ / checkpoints_ : 0.0},
                      {"bytes", checkpoint_bytes_},
                      {"wall_interval_s", sim.params().run.checkpoint_wall_interval}};
  j["energy_watch"] = {{"floor_j", watch_.floor_j()},
                       {"relative_to_hull_work", analysis::EnergyWatch::kRelative},
                       {"events", events}};
  write_file_atomic((fs::path(dir_) / "summary.json").string(), j.dump(2) + "\n");
  std::error_code ec;
  for (const char* name : {"forces.csv", "energy.csv"}) {
    fs::rename(fs::path(dir_) / (std::string(name) + ".part"), fs::path(dir_) / name, ec);
    if (ec) throw OutputError(dir_ + "/" + name + ": cannot rename into place: " + ec.message());
  }
  finished_ = true;
}

}  // namespace icedem
