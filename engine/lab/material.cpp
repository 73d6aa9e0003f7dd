#include "lab/material.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace icedem {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// A property not targeted is not measured: null, not 0 Pa, in the JSON.
json or_null(double pa) {
  return pa > 0 ? json(pa) : json(nullptr);
}
double of_json(const json& j) {
  return j.is_null() ? 0.0 : j.get<double>();
}

json round_json(const CalibrationRound& r) {
  return {{"bond_modulus", r.bond_modulus},
          {"bond_strength", r.bond_strength},
          {"bond_shear_strength", r.bond_shear_strength},
          {"contact_kn", r.contact_kn},
          {"flexural_strength", r.flexural_strength},
          {"flexural_strength_sd", r.flexural_strength_sd},
          {"youngs_modulus", r.youngs_modulus},
          {"youngs_modulus_sd", r.youngs_modulus_sd},
          {"compressive_strength", or_null(r.compressive_strength)},
          {"compressive_strength_sd",
           r.compressive_strength > 0 ? json(r.compressive_strength_sd) : json(nullptr)}};
}

CalibrationRound round_of(const json& j) {
  CalibrationRound r;
  r.bond_modulus = j.at("bond_modulus"), r.bond_strength = j.at("bond_strength");
  r.bond_shear_strength = j.at("bond_shear_strength"), r.contact_kn = j.at("contact_kn");
  r.flexural_strength = j.at("flexural_strength"),
  r.flexural_strength_sd = j.at("flexural_strength_sd");
  r.youngs_modulus = j.at("youngs_modulus"), r.youngs_modulus_sd = j.at("youngs_modulus_sd");
  r.compressive_strength = of_json(j.at("compressive_strength")),
  r.compressive_strength_sd = of_json(j.at("compressive_strength_sd"));
  return r;
}

json calibration_json(const Calibration& c) {
  json rounds = json::array();
  for (const auto& r : c.rounds) rounds.push_back(round_json(r));
  return {{"targets",
           {{"flexural_strength", or_null(c.targets.flexural_strength)},
            {"youngs_modulus", or_null(c.targets.youngs_modulus)},
            {"compressive_strength", or_null(c.targets.compressive_strength)}}},
          {"realisations", c.realisations},
          {"sets_contact_kn", c.sets_contact_kn},
          {"wall_seconds", c.wall_seconds},
          {"rounds", rounds}};
}

}  // namespace

std::string calibration_cache_dir() {
  if (const char* d = std::getenv("ICEDEM_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d)
    return (fs::path(d) / "icedem").string();
  if (const char* d = std::getenv("HOME"); d && *d)
    return (fs::path(d) / ".cache" / "icedem").string();
  return "";
}

std::string calibration_cache_file(const Params& p) {
  const std::string dir = calibration_cache_dir();
  if (dir.empty()) return "";
  char name[64];
  std::snprintf(name, sizeof name, "calibration-%016llx.json",
                static_cast<unsigned long long>(fnv1a(calibration_key(p))));
  return (fs::path(dir) / name).string();
}

bool store_calibration(const Params& p, const Calibration& c) {
  const std::string file = calibration_cache_file(p);
  if (file.empty()) return false;
  std::error_code ec;
  fs::create_directories(fs::path(file).parent_path(), ec);
  json j = calibration_json(c);
  j["key"] = calibration_key(p);
  const std::string tmp = file + ".part." + std::to_string(static_cast<long long>(::getpid()));
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    if (!out) {
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, file, ec);
  if (ec) fs::remove(tmp, ec);
  return !ec;
}

MaterialDerivation derive_material(Params& p) {
  MaterialDerivation m;
  const CalibrationTargets T = targets_of(p);
  if (!T.any()) return m;
  m.derived = true;
  const std::string key = calibration_key(p);
  m.cache_file = calibration_cache_file(p);
  if (!m.cache_file.empty()) {
    std::ifstream in(m.cache_file);
    if (in) {
      try {
        const json j = json::parse(in);
        if (j.at("key").get<std::string>() == key) {
          Calibration& c = m.calibration;
          c.targets = T;
          c.realisations = j.at("realisations");
          c.sets_contact_kn = j.at("sets_contact_kn");
          c.wall_seconds = j.at("wall_seconds");
          for (const auto& r : j.at("rounds")) c.rounds.push_back(round_of(r));
          m.cached = !c.rounds.empty();
        }
      } catch (const std::exception&) {
        m.cached = false;  // a damaged or foreign file: calibrate again, and replace it
      }
    }
  }
  if (!m.cached) {
    m.calibration = calibrate(p, T);
    store_calibration(p, m.calibration);
  }
  m.calibration.bending.clear(), m.calibration.compression.clear();
  apply_calibration(p, m.calibration);
  return m;
}

std::string material_json(const Params& p, const MaterialDerivation& m) {
  if (!m.derived) return "null";
  json j = calibration_json(m.calibration);
  j["cached"] = m.cached;
  j["packing"] = p.ice.packing;
  json derived;
  for (const auto& k : p.derived) {
    if (k == "bond.modulus")
      derived[k] = p.bond.modulus;
    else if (k == "bond.strength")
      derived[k] = p.bond.strength;
    else if (k == "bond.shear_strength")
      derived[k] = p.bond.shear_strength;
    else if (k == "contact.kn")
      derived[k] = p.contact.kn;
    else if (k == "wall.kn")
      derived[k] = p.wall.kn;
  }
  j["derived"] = derived;
  j["measured"] = round_json(m.calibration.result());
  return j.dump();
}

}  // namespace icedem
