#include "lab/lab_test.h"

#include "analysis/floating_beam.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <omp.h>

#include "geometry/ice_cover.h"
#include "geometry/packing.h"
#include "sim/simulation.h"

namespace icedem {
namespace {

constexpr double kRampPeriods = 2;  // the loaders' speed ramps up over this many periods

// The standard specimen (m) for ice of thickness h; the options may override length and width.
struct Geometry {
  double length, width;                 // along the load path (the beam's axis), across it
  double lever;                         // L of the strength formula: span, or root to load
  double root = 0;                      // cantilever: length of the clamped root at x < root
  double load_x = 0;                    // where the loading roller presses (specimen frame)
  double support_a = 0, support_b = 0;  // three-point bending: the supports' x
};

// beta (1/m): Hetenyi's wavenumber of the floating beam, estimated before the test (the
// floating-edge beam's length follows from it).
Geometry geometry(LabTest test, double h, double d, double beta, const LabOptions& o) {
  Geometry g{};
  // At least eight particles across: a narrower beam of one random layer holds two or three,
  // and its strength then scatters by 50 % between realisations; at eight, by 13 to 26 %
  // (standard deviation over 12 realisations cut along x, at 45 deg and along y).
  const double b = std::max(2 * h, 8 * d);
  switch (test) {
    case LabTest::kThreePointBending:
      g.width = o.width > 0 ? o.width : b;
      // An odd number of particles along a lattice (length 14 h + d): the supports, h + d/2 in
      // from the ends, and mid-span then fall on particle columns, so the rollers press on
      // particles right where the formula puts them.
      g.lever = o.length > 0 ? o.length - 2 * h - d : 12 * h;
      g.length = g.lever + 2 * h + d;
      g.load_x = 0.5 * g.length;
      g.support_a = h + 0.5 * d;
      g.support_b = g.length - h - 0.5 * d;
      break;
    case LabTest::kCantilever:
      g.width = o.width > 0 ? o.width : b;
      g.root = 2 * h;
      g.length = (o.length > 0 ? o.length : 8 * h) + g.root;
      g.load_x = g.length - 0.5 * h;
      g.lever = g.load_x - g.root;
      break;
    case LabTest::kCompression:
      g.width = o.width > 0 ? o.width : b;
      g.length = o.length > 0 ? o.length : 2.5 * g.width;
      g.lever = g.length;
      break;
    case LabTest::kFloatingEdge:
      // Long enough to stand for a semi-infinite beam: at beta x = 1.5 pi the edge load's
      // deflection has decayed to exp(-1.5 pi) = 0.9 % of its value at the edge, so the free far
      // end changes the edge's deflection by about that.
      g.width = o.width > 0 ? o.width : b;
      g.length = o.length > 0 ? o.length : 1.5 * kPi / beta;
      g.load_x = 0.5 * d;           // on the first particles in from the edge x = 0
      g.lever = 0.25 * kPi / beta;  // where the moment peaks, from the load
      break;
  }
  return g;
}

}  // namespace

bool parse_lab_test(const std::string& name, LabTest* test) {
  if (name == "three-point-bending") return *test = LabTest::kThreePointBending, true;
  if (name == "cantilever") return *test = LabTest::kCantilever, true;
  if (name == "compression") return *test = LabTest::kCompression, true;
  if (name == "floating-edge") return *test = LabTest::kFloatingEdge, true;
  return false;
}

const char* lab_test_name(LabTest test) {
  switch (test) {
    case LabTest::kThreePointBending:
      return "three-point-bending";
    case LabTest::kCantilever:
      return "cantilever";
    case LabTest::kCompression:
      return "compression";
    case LabTest::kFloatingEdge:
      return "floating-edge";
  }
  return "";
}

std::string lab_refusal(const Params& scene, const LabOptions& o) {
  if (o.loader_width > 0 && o.test != LabTest::kFloatingEdge)
    return "a loader width is for the floating-edge test only";
  if (!(std::isfinite(o.speed) && o.speed >= 0) ||
      !(std::isfinite(o.loader_width) && o.loader_width >= 0))
    return "the loader's speed and width must be finite and >= 0";
  const double rho = scene.ice.density;
  if (o.test == LabTest::kFloatingEdge &&
      !(scene.water.enabled && scene.run.gravity > 0 && rho > 0 && rho < scene.water.density))
    return "the floating-edge test floats its beam: it needs water.enabled = true, run.gravity > "
           "0 and 0 < ice.density < water.density";
  return "";
}

LabResult run_lab_test(const Params& scene, const LabOptions& o,
                       const std::function<void(Simulation&)>& at_end) {
  const auto wall0 = std::chrono::steady_clock::now();
  // One thread: a specimen of a few hundred spheres gives a step too little work to share (two
  // threads made a three-point bending test take 10.8, 31.7 and 430 s where one thread takes
  // 2.2 s, on this 2-core machine). Restored on return.
  struct SerialScope {
    int outer = omp_get_max_threads();
    SerialScope() { omp_set_num_threads(1); }
    ~SerialScope() { omp_set_num_threads(outer); }
  } serial;
  const double h = scene.ice.thickness;
  // The packing the scene makes, over a plate that holds the specimen at its angle.
  const bool floating = o.test == LabTest::kCantilever || o.test == LabTest::kFloatingEdge;
  if (const std::string why = lab_refusal(scene, o); !why.empty()) throw std::invalid_argument(why);
  const double rho = scene.ice.density, rho_w = scene.water.density, grav = scene.run.gravity;
  // The sheet's modulus before the test: the measured one the scene gives, else the cubic
  // lattice's E_b pi lambda^2 / 4 (used for the floating beam's length and the loading rate).
  const double lam = scene.bond.radius_ratio;
  const double E_est = scene.ice.youngs_modulus > 0
                           ? scene.ice.youngs_modulus
                           : std::max(scene.bond.modulus * kPi * lam * lam / 4, 1.0);
  // Hetenyi's wavenumber, (3 rho_w g / (E h^3))^(1/4) (1/m).
  const double beta_est = floating ? analysis::hetenyi_beta_per_m(E_est, h, rho_w, grav) : 1.0 / h;
  PackingSpec spec = packing_spec(scene.ice);
  Geometry g = geometry(o.test, h, count_packing(spec).diameter, beta_est, o);
  spec.seed += static_cast<uint64_t>(o.seed_offset);
  const double th = o.angle_deg * kPi / 180, c = std::cos(th), s = std::sin(th);
  // A lattice specimen along x is the packing's own plate (whole cells); any other is cut from a
  // larger plate, its edges ragged as a sawn beam's. The random packing is always cut, from well
  // inside its plate: against a plate's walls its discs line up in rows along them (on a plate
  // of the specimen's size the bonds within 15 deg of x are 1.25 to 1.45 times their share,
  // 1.05 on a 60 m plate), and that order, not the material, made beams along x up to
  // 28 % stronger than at 45 deg. Four mean diameters of margin put the cut past it.
  const bool random = spec.type == PackingType::kRandom;
  const bool turned = random || std::abs(std::sin(th)) > 1e-12 || c < 0;
  const double margin = random ? std::max(2 * h, 4 * count_packing(spec).diameter) : h;
  spec.length = turned ? std::abs(g.length * c) + std::abs(g.width * s) + 2 * margin : g.length;
  spec.width = turned ? std::abs(g.length * s) + std::abs(g.width * c) + 2 * margin : g.width;
  Packing pk;
  try {
    pk = make_packing(spec);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("the ") + lab_test_name(o.test) + " specimen, " +
                                std::to_string(g.length) + " x " + std::to_string(g.width) + " x " +
                                std::to_string(h) + " m: " + e.what());
  }
  // Unturned, the specimen is the packing's own plate: a lattice fills whole cells, so the
  // width in the formulas is the cells' (ny d), not the nominal one, which may hold a fraction
  // of a particle more.
  if (!turned && pk.size() > 0) g.width = pk.width;
  if (pk.diameter > g.width + 1e-12 || pk.diameter > g.length + 1e-12 || pk.size() == 0)
    throw std::invalid_argument(std::string("the ") + lab_test_name(o.test) + " specimen, " +
                                std::to_string(g.length) + " x " + std::to_string(g.width) +
                                " m in plan, is smaller than its particles (diameter " +
                                std::to_string(pk.diameter) + " m)");
  // Cut: the specimen frame has x along the axis; keep the spheres whose centres fall in it.
  const Vec3 mid{0.5 * spec.length, 0.5 * spec.width, 0};
  std::vector<int> keep_index(pk.size(), -1);
  std::vector<Vec3> pos;
  for (int k = 0; k < pk.size(); ++k) {
    Vec3 q = pk.pos[k];
    if (turned) {
      const Vec3 d = q - mid;
      q = {c * d.x + s * d.y + 0.5 * g.length, -s * d.x + c * d.y + 0.5 * g.width, q.z};
      if (q.x < 0 || q.x > g.length || q.y < 0 || q.y > g.width) continue;
    }
    keep_index[k] = static_cast<int>(pos.size());
    pos.push_back(q);
  }
  const int n_spec = static_cast<int>(pos.size());
  if (n_spec < 2)
    throw std::invalid_argument(std::string("the ") + lab_test_name(o.test) +
                                " specimen holds fewer than two particles");

  // The laboratory: dry and free of gravity, but for the cantilever, which floats in situ.
  Params p = scene;
  p.ship.enabled = false;
  p.boundary.enabled = false;
  p.contact.enabled = true;
  p.water.enabled = floating && scene.water.enabled;
  p.run.gravity = floating ? scene.run.gravity : 0.0;
  p.run.dt = 0;
  const double z0 =
      p.water.enabled && rho < p.water.density ? p.water.level - rho / p.water.density * h : 0.0;

  // Loaders: rows of fixed spheres of diameter h, each row set where its first sphere just
  // touches the specimen (no overlap at the start, no free travel).
  const double rl = 0.5 * h;
  struct Row {
    std::vector<int> index;
    Vec3 dir;  // the direction it moves, into the specimen
  };
  std::vector<Row> rows;
  std::vector<Vec3> lpos;
  // How far a loader sphere at `at` can come along -dir... : the position along `axis` (sign
  // +1: approaching from above / the right, -1: from below / the left) where it first touches.
  auto touch = [&](const std::vector<Vec3>& at, int axis, double sign) {
    double best = sign > 0 ? -INFINITY : INFINITY;
    for (int k = 0; k < pk.size(); ++k) {
      const int q = keep_index[k];
      if (q < 0) continue;
      const double reach = pk.radius[k] + rl;
      for (const Vec3& a : at) {
        double d2 = 0;
        for (int e = 0; e < 3; ++e)
          if (e != axis) d2 += (a[e] - pos[q][e]) * (a[e] - pos[q][e]);
        if (d2 >= reach * reach) continue;
        const double z = pos[q][axis] + sign * std::sqrt(reach * reach - d2);
        best = sign > 0 ? std::max(best, z) : std::min(best, z);
      }
    }
    return best;
  };
  // Spheres half a radius apart, overlapping: a roller or platen with bumps of 3 % of its
  // radius, not a row of balls a particle can slip between. They are fixed, so the forces
  // between them cancel in a row's sum and their springs' energy never changes.
  const double pitch = 0.5 * rl;
  const int my = std::max(1, static_cast<int>(std::ceil(g.width / pitch)) + 1);
  // A roller sits over the particle nearest its nominal place among those whose surface on its
  // side is within a quarter diameter of the outermost: it presses on a particle, not between
  // two (which would wedge them apart and add a tension to the section). Returns its x.
  auto roller = [&](double x_nominal, double sign, bool moving) {
    double outer = sign > 0 ? -INFINITY : INFINITY;
    for (int k = 0; k < pk.size(); ++k)
      if (keep_index[k] >= 0) {
        const double surface = pos[keep_index[k]].z + sign * pk.radius[k];
        outer = sign > 0 ? std::max(outer, surface) : std::min(outer, surface);
      }
    double x = x_nominal, best = INFINITY;
    for (int k = 0; k < pk.size(); ++k) {
      const int q = keep_index[k];
      if (q < 0 || std::abs(pos[q].z + sign * pk.radius[k] - outer) > 0.25 * pk.diameter) continue;
      if (std::abs(pos[q].x - x_nominal) < best)
        best = std::abs(pos[q].x - x_nominal), x = pos[q].x;
    }
    // The loading roller spans the width, or the loader's width centred on it (a patch load).
    const double span = moving && o.loader_width > 0 ? std::min(o.loader_width, g.width) : g.width;
    const int ml = span < g.width ? std::max(1, static_cast<int>(std::ceil(span / pitch)) + 1) : my;
    std::vector<Vec3> at;
    for (int k = 0; k < ml; ++k)
      at.push_back({x,
                    0.5 * (g.width - span) + span * k / (ml - 1.0 + (ml == 1)) +
                        (ml == 1 ? 0.5 * span : 0.0),
                    0});
    const double z = touch(at, 2, sign);
    if (!std::isfinite(z))
      throw std::invalid_argument(std::string("the ") + lab_test_name(o.test) +
                                  " specimen has no particle under a roller");
    Row r;
    r.dir = moving ? Vec3{0, 0, -sign} : Vec3{};
    for (Vec3 a : at) {
      // Each sphere seated on the specimen where it meets it (a random layer's surface is
      // uneven; a roller touching only its highest particle would let the beam roll over).
      const double zk = touch({a}, 2, sign);
      a.z = std::isfinite(zk) ? zk : z;
      r.index.push_back(n_spec + static_cast<int>(lpos.size()));
      lpos.push_back(a);
    }
    rows.push_back(r);
    return x;
  };
  switch (o.test) {
    case LabTest::kThreePointBending:
      g.load_x = roller(g.load_x, +1, true);
      g.support_a = roller(g.support_a, -1, false);
      g.support_b = roller(g.support_b, -1, false);
      g.lever = g.support_b - g.support_a;
      break;
    case LabTest::kCantilever:
      g.load_x = roller(g.load_x, +1, true);
      g.lever = g.load_x - g.root;
      break;
    case LabTest::kFloatingEdge:
      g.load_x = roller(g.load_x, +1, true);
      break;
    case LabTest::kCompression: {
      const int mz = std::max(1, static_cast<int>(std::ceil(h / pitch)) + 1);
      for (double sign : {-1.0, 1.0}) {
        std::vector<Vec3> at;
        for (int a = 0; a < my; ++a)
          for (int b = 0; b < mz; ++b)
            at.push_back({0, g.width * a / (my - 1.0 + (my == 1)), h * b / (mz - 1.0 + (mz == 1))});
        const double x = touch(at, 0, sign);
        Row r;
        r.dir = {-sign, 0, 0};
        for (Vec3 a : at) {
          const double xk = touch({a}, 0, sign);  // seated, as the rollers are
          a.x = std::isfinite(xk) ? xk : x;
          r.index.push_back(n_spec + static_cast<int>(lpos.size()));
          lpos.push_back(a);
        }
        rows.push_back(r);
      }
      break;
    }
  }

  Particles P;
  P.resize(n_spec + static_cast<int>(lpos.size()));
  double mean_mass = 0;
  for (int k = 0; k < pk.size(); ++k) {
    const int q = keep_index[k];
    if (q < 0) continue;
    set_sphere(P, q, pos[q] + Vec3{0, 0, z0}, pk.radius[k], rho);
    P.volume[q] = pk.volume[k];
    P.cell_height[q] = pk.cell_height;
    P.mass[q] = rho * pk.volume[k];
    P.inertia[q] = 0.4 * P.mass[q] * pk.radius[k] * pk.radius[k];
    mean_mass += P.mass[q] / n_spec;
    if (o.test == LabTest::kCantilever && pos[q].x < g.root) P.flags[q] |= kFixed;
  }
  for (size_t k = 0; k < lpos.size(); ++k) {
    const int q = n_spec + static_cast<int>(k);
    set_sphere(P, q, lpos[k] + Vec3{0, 0, z0}, rl, rho);
    P.mass[q] = 10 * mean_mass;  // fixed: a mass only for the step limit, kept out of its way
    P.inertia[q] = 0.4 * P.mass[q] * rl * rl;
    P.flags[q] |= kFixed;
  }
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [i, j] : pk.bonds)
    if (keep_index[i] >= 0 && keep_index[j] >= 0) pairs.emplace_back(keep_index[i], keep_index[j]);
  const bool bonded = p.bond.enabled && p.bond.strength > 0 && p.bond.shear_strength > 0;
  Bonds B = bonded ? make_bonds(P, pairs, p.bond) : Bonds{};

  // The loading rate, from estimates of the specimen's stiffness and strength: the cubic
  // lattice's E = E_b pi lambda^2 / 4; sigma_f about the bond strength (measured 0.67 of it on
  // one cubic layer, 0.6 random, 1.3 hcp); sigma_c about twice the weaker of the bond's tensile
  // and shear strengths (measured 1.8 to 3 times). The estimates err low: a specimen that fails
  // after its estimate is loaded more slowly, which is right (Lab.* rate test), while one that
  // failed within a few periods would be loaded dynamically, and compression, whose cracks grow
  // before the peak, then reads strong. The weaker strength, not the stronger, so that raising
  // the shear strength far past what limits the prism does not speed its loading.
  const double E = std::max(p.bond.modulus * kPi * lam * lam / 4, 1.0);
  const double sigma = std::max(o.test == LabTest::kCompression
                                    ? 2 * std::min(p.bond.strength, p.bond.shear_strength)
                                    : p.bond.strength,
                                1.0);
  const double L = g.lever;
  double omega = 0, delta_f = 0;
  switch (o.test) {
    case LabTest::kThreePointBending:
      omega = std::pow(kPi / L, 2) * std::sqrt(E * h * h / (12 * rho));
      delta_f = sigma * L * L / (6 * E * h);
      break;
    case LabTest::kCantilever:
      omega = std::pow(1.875 / L, 2) * std::sqrt(E * h * h / (12 * rho));
      delta_f = 2 * sigma * L * L / (3 * E * h);
      break;
    case LabTest::kCompression:
      omega = kPi / L * std::sqrt(E / rho);
      delta_f = sigma / E * L;
      break;
    case LabTest::kFloatingEdge:
      // The free floating beam's lowest modes, heave and pitch, are its rigid motions on the
      // water's spring: omega0 = sqrt(rho_w g / (rho_i h)). The edge's deflection at Hetenyi's
      // failure load P_f = sigma_f b h^2 beta / 1.934: w(0) = 2 P_f beta / (rho_w g b).
      omega = std::sqrt(rho_w * grav / (rho * h));
      delta_f = 2 * sigma * h * h * beta_est * beta_est / (1.934 * rho_w * grav);
      break;
  }
  // A loader speed given (an impact, as a hull's): the loader meets the specimen at that speed,
  // with no ramp; the samples still cover the elastic estimate of failure in 100 steps.
  const double period = 2 * kPi / omega;
  const double v = o.speed > 0 ? o.speed : delta_f / (o.periods * period);
  const double t_fail = delta_f / v;
  const double ramp_time = o.speed > 0 ? 0.0 : kRampPeriods * period;
  const double speed = o.test == LabTest::kCompression ? 0.5 * v : v;  // two platens close at v

  LabResult res;
  res.test = o.test;
  res.length = g.length;
  res.width = g.width;
  res.thickness = h;
  res.lever = L;
  res.rate = v;
  res.particles = n_spec;
  res.bonds = B.size();

  Simulation sim(p, nullptr, std::move(P), std::move(B));
  res.dt = sim.dt();
  // The specimen's own deflection or strain, by least squares over its free particles, so a
  // few particles pressed in locally under a loader (and excluded: those touching one at the
  // start) or a random packing's odd one weigh little:
  //   bending: the downward displacements w_i fitted by c0 + c1 x_i + C s(x_i), s beam
  //     theory's deflection per unit P / (E I) (below); the rigid terms take the seat on the
  //     supports or the root's give. Then C = P / (E I): E = (dP/dC) / I.
  //   compression: the axial displacements u_i of the middle 60 % of the length fitted by
  //     c0 - eps x_i; sigma = E eps: E = (dP/d eps) / (b h).
  // Beam theory's s(x) (three-point bending: below). Cantilever, a from the root face: a^2 (3 L -
  // a) / 6; past the load, L^2 (2 L + 3 (a - L)) / 6.
  const Particles& Q = sim.particles();
  // The rollers sit on particles, so the load may be off mid-span by up to half a diameter:
  // the load at a from the first support, a' = L - a from the second.
  const double la = g.load_x - g.support_a, lb = L - la;
  auto shape = [&](double x) {
    if (o.test == LabTest::kThreePointBending) {
      const double u = x - g.support_a;  // from the first support
      // Simply supported, point load at a: w = b' u (L^2 - b'^2 - u^2) / (6 L) for u <= a, the
      // mirror image beyond; on the overhangs the supports' slopes carry on.
      auto inside = [&](double xs) {
        return xs <= la ? lb * xs * (L * L - lb * lb - xs * xs) / (6 * L)
                        : la * (L - xs) * (L * L - la * la - (L - xs) * (L - xs)) / (6 * L);
      };
      if (u < 0) return u * lb * (L * L - lb * lb) / (6 * L);
      if (u > L) return -(u - L) * la * (L * L - la * la) / (6 * L);
      return inside(u);
    }
    const double a = x - g.root;
    return a <= L ? a * a * (3 * L - a) / 6 : L * L * (2 * L + 3 * (a - L)) / 6;
  };
  // The floating edge: the deflection w(x) = w(0) exp(-u) cos(u), u = beta (x - x_load), is
  // 1 - u + u^3 / 3 - ...: a line to second order. So a line fitted over the free particles with
  // 0 < u <= 0.4 gives the edge's deflection w(0) as its intercept (the cubic term shifts it by
  // under 0.5 %) and beta as minus its slope over the intercept (about 4 % low).
  const double edge_reach = 0.4 / beta_est;
  const bool edge = o.test == LabTest::kFloatingEdge;
  std::vector<int> fit;
  for (int q = 0; q < n_spec; ++q) {
    if (Q.flags[q] & kFixed) continue;
    if (o.test == LabTest::kCompression && std::abs(Q.pos[q].x - 0.5 * g.length) > 0.3 * g.length)
      continue;
    if (edge && !(Q.pos[q].x > g.load_x && Q.pos[q].x - g.load_x <= edge_reach)) continue;
    bool touched = false;
    for (size_t k = 0; k < lpos.size() && !touched; ++k)
      touched = norm(Q.pos[q] - Q.pos[n_spec + static_cast<int>(k)]) < 1.05 * (Q.radius[q] + rl);
    if (!touched) fit.push_back(q);
  }
  if (fit.size() < 4)
    throw std::invalid_argument(std::string("the ") + lab_test_name(o.test) +
                                " specimen has too few free particles to measure");
  std::vector<Vec3> x0(Q.pos.begin(), Q.pos.begin() + n_spec);
  // Least squares y ~ sum_k c_k f_k over the fit particles (m = 2 or 3 functions); returns the
  // last coefficient.
  auto solve = [&](auto&& f, auto&& y, int m) {
    double A[3][3] = {}, rhs[3] = {};
    for (int q : fit) {
      double fv[3] = {};
      f(q, fv);
      const double yq = y(q);
      for (int i = 0; i < m; ++i) {
        rhs[i] += fv[i] * yq;
        for (int j = 0; j < m; ++j) A[i][j] += fv[i] * fv[j];
      }
    }
    for (int i = 0; i < m; ++i) {  // Gaussian elimination with partial pivoting
      int piv = i;
      for (int r = i + 1; r < m; ++r)
        if (std::abs(A[r][i]) > std::abs(A[piv][i])) piv = r;
      for (int j = 0; j < m; ++j) std::swap(A[i][j], A[piv][j]);
      std::swap(rhs[i], rhs[piv]);
      for (int r = i + 1; r < m; ++r) {
        const double f2 = A[r][i] / A[i][i];
        for (int j = i; j < m; ++j) A[r][j] -= f2 * A[i][j];
        rhs[r] -= f2 * rhs[i];
      }
    }
    double c3[3] = {};
    for (int i = m - 1; i >= 0; --i) {
      double acc = rhs[i];
      for (int j = i + 1; j < m; ++j) acc -= A[i][j] * c3[j];
      c3[i] = acc / A[i][i];
    }
    return c3[m - 1];
  };
  const double x_scale = g.length, s_scale = std::max(std::abs(shape(g.load_x)), 1e-300);
  // The floating edge's fitted line: intercept w(0) and slope (m, -).
  auto edge_line = [&](double* slope_out) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int q : fit) {
      const double u = x0[q].x - g.load_x, w = x0[q].z - Q.pos[q].z;
      sx += u, sy += w, sxx += u * u, sxy += u * w;
    }
    const double n = static_cast<double>(fit.size()), den = n * sxx - sx * sx;
    const double b1 = den != 0 ? (n * sxy - sx * sy) / den : 0;
    if (slope_out) *slope_out = b1;
    return (sy - b1 * sx) / n;
  };
  // The fitted coefficient: C = P / (E I) (bending), the strain eps (compression) or the edge's
  // deflection w(0) (floating edge).
  auto measure = [&]() {
    if (edge) return edge_line(nullptr);
    if (o.test == LabTest::kCompression)
      return -solve([&](int q, double* fv) { fv[0] = 1, fv[1] = x0[q].x; },
                    [&](int q) { return Q.pos[q].x - x0[q].x; }, 2);
    return solve(
               [&](int q, double* fv) {
                 fv[0] = 1, fv[1] = x0[q].x / x_scale, fv[2] = shape(x0[q].x) / s_scale;
               },
               [&](int q) { return x0[q].z - Q.pos[q].z; }, 3) /
           s_scale;
  };
  auto load = [&]() {
    double f = 0;
    if (o.test == LabTest::kCompression) {  // rows[0] the left platen, rows[1] the right
      for (int q : rows[0].index) f -= Q.force[q].x;
      for (int q : rows[1].index) f += Q.force[q].x;
      return 0.5 * f;
    }
    for (int q : rows[0].index) f += Q.force[q].z + Q.mass[q] * p.run.gravity;
    return f;
  };

  // The failure load, as a testing machine reads it: the peak of the load averaged over each
  // sample interval (1 % of the failure estimate, as forces.csv averages) before the load
  // first falls below half of that peak, when the specimen has broken through. Not the load
  // at the first broken bond: in a random packing a crack that starts at the critical
  // section is often arrested, and the beam carries more (measured: first-break strengths
  // scattering 0.33 to 0.92 MPa over 36 beams of one bond strength). The averaging also
  // keeps out the spike of a broken beam's elastic snap-back into the loader. The run stops
  // two periods after the fall (the picture shows the open crack).
  std::vector<double> shape_beta;  // floating edge: beta from the deflection's shape, per sample
  // Broken through: the load falls below half its peak. A floating beam's broken piece still
  // floats under the loader and carries about 3/4 of the peak (measured: 59 kN falling to 41
  // to 48 kN on one cubic layer), so there the fall is to 0.85 of the peak, and counts only once
  // a bond has broken: a beam met at a speed rings on the water, and its load swings by more.
  const double fall = edge ? 0.85 : 0.5;
  const double sample_every = t_fail / 100;
  double next_sample = sample_every, t_peak = 0, disp = 0, f_sum = 0;
  long long f_steps = 0;
  const double t_max = 30 * t_fail;
  bool failed = false;
  double t_failed = 0;
  while (sim.time() < t_max) {
    const double ramp = ramp_time > 0 ? std::min(1.0, sim.time() / ramp_time) : 1.0;
    for (const Row& r : rows)
      for (int q : r.index) sim.set_velocity(q, r.dir * (speed * ramp));
    sim.step();
    if (edge && !std::isfinite(res.first_damage_time)) {
      const Bonds& Bd = sim.bonds();  // the most overloaded of the bonds past it this step
      int worst = -1;
      for (int e = 0; e < Bd.size(); ++e)
        if (Bd.kappa[e] >= 1 && (worst < 0 || Bd.kappa[e] > Bd.kappa[worst])) worst = e;
      if (worst >= 0) {
        res.first_damage_time = sim.time();
        res.first_damage_distance = 0.5 * (x0[Bd.i[worst]].x + x0[Bd.j[worst]].x) - g.load_x;
      }
    }
    disp += (o.test == LabTest::kCompression ? 2 : 1) * speed * ramp * sim.dt();
    const double f = load();
    f_sum += f;
    ++f_steps;
    if (sim.time() >= next_sample) {
      const double mean_f = f_sum / static_cast<double>(f_steps);
      f_sum = 0, f_steps = 0;
      next_sample += sample_every;
      res.t.push_back(sim.time());
      res.displacement.push_back(disp);
      // The curve's specimen axis: the beam's own deflection at the load point (C s(x_load)), or
      // the shortening over the fitted middle of the prism (eps times 0.6 of its length).
      const double c_now = measure();
      res.deflection.push_back(o.test == LabTest::kCompression ? c_now * 0.6 * g.length
                               : edge                          ? c_now
                                                               : c_now * shape(g.load_x));
      if (edge) {  // the shape's beta at this sample; its median over the elastic part, below
        double b1 = 0;
        const double w0 = edge_line(&b1);
        shape_beta.push_back(w0 > 0 ? -b1 / w0 : NAN);
      }
      res.force.push_back(mean_f);
      if (!failed) {
        if (mean_f > res.peak_force) res.peak_force = mean_f, t_peak = sim.time();
        if (res.peak_force > 0 && mean_f < fall * res.peak_force &&
            (!edge || sim.bonds_broken() > 0))
          failed = true, t_failed = sim.time();
      }
    }
    if (failed && sim.time() > t_failed + 2 * period) break;
  }
  res.steps = sim.steps();
  res.bonds_broken = sim.bonds_broken();
  const double b = g.width;
  switch (o.test) {
    // The largest moment P a a' / L under the load (P L / 4 at mid-span): sigma = 6 M / (b h^2).
    case LabTest::kThreePointBending:
      res.strength = 6 * res.peak_force * la * lb / (L * b * h * h);
      break;
    case LabTest::kCantilever:
      res.strength = 6 * res.peak_force * L / (b * h * h);
      break;
    case LabTest::kCompression:
      res.strength = res.peak_force / (b * h);
      break;
    case LabTest::kFloatingEdge:
      break;  // below, once beta is measured
  }
  // Modulus from the elastic part of the curve: loads from 10 % to 50 % of the peak, before it.
  size_t end = 0;
  while (end < res.t.size() && res.t[end] <= t_peak) ++end;
  // The floating edge's foundation is linear only while the loaded edge stays above water:
  // once its deflection passes the freeboard, the water floods the top, the buoyancy of the
  // part pushed under stops growing, and the edge softens (measured: half Hetenyi's stiffness
  // at 10 to 50 % of the peak, which comes at 15 times the freeboard). Its elastic slope is
  // therefore fitted over deflections of 10 % to 60 % of the freeboard h (1 - rho_i / rho_w),
  // and below half the peak load (the other tests take 10 % to 50 % of the peak).
  const double freeboard = h * (1 - rho / rho_w);
  std::vector<char> elastic_sample(res.t.size(), 0);
  for (size_t q = 0; q < end; ++q)
    elastic_sample[q] =
        res.force[q] <= 0.5 * res.peak_force &&
        (edge ? res.deflection[q] >= 0.1 * freeboard && res.deflection[q] <= 0.6 * freeboard
              : res.force[q] >= 0.1 * res.peak_force);
  double k = NAN;
  {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (size_t q = 0; q < end; ++q) {
      if (!elastic_sample[q]) continue;
      const double x = res.deflection[q], y = res.force[q];
      sx += x, sy += y, sxx += x * x, sxy += x * y;
      ++n;
    }
    const double den = n * sxx - sx * sx;
    if (n >= 3 && den != 0) k = (n * sxy - sx * sy) / den;
  }
  const double I = b * h * h * h / 12;
  // Bending: the deflection axis is C s(x_load), C = P / (E I); compression: eps 0.6 length.
  res.modulus =
      o.test == LabTest::kCompression ? k / (b * h) * (0.6 * g.length) : k * shape(g.load_x) / I;
  if (edge) {
    // Hetenyi: w(0) = 2 P beta / (rho_w g b), so the edge's stiffness k = dP/dw(0) gives beta =
    // rho_w g b / (2 k), and beta = (3 rho_w g / (E h^3))^(1/4) gives E; the moment's peak
    // 0.3224 P / beta gives sigma_f = 6 M / (b h^2) = 1.934 P_f / (b h^2 beta).
    res.edge_stiffness = k;
    res.beta = k > 0 ? rho_w * grav * b / (2 * k) : NAN;
    res.modulus = 3 * rho_w * grav / (std::pow(res.beta, 4) * h * h * h);
    res.strength = 1.934 * res.peak_force / (b * h * h * res.beta);
    res.lever = 0.25 * kPi / res.beta;
    std::vector<double> elastic;  // the shape's beta over the elastic samples
    for (size_t q = 0; q < end; ++q)
      if (elastic_sample[q] && std::isfinite(shape_beta[q])) elastic.push_back(shape_beta[q]);
    if (!elastic.empty()) {
      std::sort(elastic.begin(), elastic.end());
      res.beta_shape = elastic[elastic.size() / 2];
    }
    // The crack: the bonds broken up to failure, by their distance from the load.
    const Bonds& Bd = sim.bonds();
    std::vector<double> xs;
    double first_t = INFINITY;
    for (int e = 0; e < Bd.size(); ++e) {
      const double tb = Bd.break_time[e];
      if (tb < 0 || tb > (failed ? t_failed : sim.time())) continue;
      const double xm = 0.5 * (x0[Bd.i[e]].x + x0[Bd.j[e]].x) - g.load_x;
      xs.push_back(xm);
      if (tb < first_t) first_t = tb, res.first_break_distance = xm;
    }
    if (!xs.empty()) {
      std::sort(xs.begin(), xs.end());
      res.crack_distance = xs[xs.size() / 2];
    }
  }
  if (edge && !(o.loader_width > 0 && o.loader_width < b) && scene.ice.youngs_modulus > 0 &&
      scene.ice.flexural_strength > 0) {
    // The continuum's beam under the same loading. Its grid: a quarter of the thickness or of
    // a particle, whichever is finer (the first crack at a bow's speed forms a few of either
    // from the load; halving it moves that distance by about one spacing, the slow one's by
    // under 1 %). The loader's contact: the DEM's, one sphere pair per particle across (the
    // distance at a bow's speed depends on it: floating_beam.h).
    analysis::FloatingBeamInput fb;
    fb.length_m = g.length, fb.width_m = b, fb.thickness_m = h;
    fb.youngs_modulus_pa = scene.ice.youngs_modulus;
    fb.flexural_strength_pa = scene.ice.flexural_strength;
    fb.ice_density = rho, fb.water_density = rho_w, fb.gravity = grav;
    fb.load_position_m = g.load_x;
    fb.flooding = true;  // the DEM's cells flood and lift out
    fb.speed_m_s = v, fb.ramp_time_s = ramp_time, fb.end_time_s = t_max;
    fb.average_window_s = sample_every;  // the DEM's load is its mean over these windows
    const double d = count_packing(spec).diameter;
    fb.dx_m = 0.25 * std::min(h, d);
    fb.contact_stiffness_n_per_m = scene.contact.kn * std::max(1.0, b / d);
    auto failure = [](const analysis::FloatingBeamResult& r) {
      LabResult::BeamFailure f;
      if (r.broke) f = {r.break_distance_m, r.peak_mean_force_n, r.break_time_s};
      return f;
    };
    const analysis::FloatingBeamResult elastic = analysis::drive_floating_beam(fb);
    res.continuum = failure(elastic);
    // Its window means beside the DEM's samples: both close window k at the first step past
    // (k + 1) W.
    res.continuum_force.assign(res.t.size(), NAN);
    for (size_t q = 0; q < elastic.samples.size() && q < res.t.size(); ++q)
      res.continuum_force[q] = elastic.samples[q].force;
    if (scene.wall.crushing_strength > 0) {
      fb.crushing_strength_pa = scene.wall.crushing_strength;
      fb.crushing_area_per_depth_m = kPi * b;
      res.continuum_crushing = failure(analysis::drive_floating_beam(fb));
    }
  }
  if (at_end) at_end(sim);
  res.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace icedem
