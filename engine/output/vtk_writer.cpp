#include "output/vtk_writer.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace icedem {
namespace {

// A file written under `path + ".tmp"` and renamed to `path` by commit().
class AtomicFile {
 public:
  explicit AtomicFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
    f_ = std::fopen(tmp_.c_str(), "wb");
    if (!f_) throw VtkError(path_ + ": cannot write the VTK file: " + std::strerror(errno));
    std::setvbuf(f_, nullptr, _IOFBF, 1 << 16);
  }
  ~AtomicFile() {
    if (f_) {
      std::fclose(f_);
      std::remove(tmp_.c_str());
    }
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void put(const char* s, size_t n) {
    if (n && std::fwrite(s, 1, n, f_) != n) fail();
  }
  void put(const char* s) { put(s, std::strlen(s)); }
  void put(const std::string& s) { put(s.data(), s.size()); }

  template <class T>
  void num(T v) {
    char buf[40];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    put(buf, static_cast<size_t>(r.ptr - buf));
  }
  void real(double v) {
    if (!std::isfinite(v)) {  // VTK's ASCII reader wants numbers; keep NaN/inf visible
      put(std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"));
      return;
    }
    num(v);
  }
  void sep(size_t k) { put(k % 8 == 7 ? "\n" : " "); }

  void commit() {
    if (std::fflush(f_) != 0) fail();
    const int rc = std::fclose(f_);
    f_ = nullptr;
    if (rc != 0) {
      std::remove(tmp_.c_str());
      throw VtkError(path_ + ": write failed (disk full?)");
    }
    std::error_code ec;
    std::filesystem::rename(tmp_, path_, ec);
    if (ec) {
      std::remove(tmp_.c_str());
      throw VtkError(path_ + ": cannot rename the finished file: " + ec.message());
    }
  }

 private:
  [[noreturn]] void fail() {
    throw VtkError(path_ + ": write failed (disk full?): " + std::strerror(errno));
  }
  std::string path_, tmp_;
  FILE* f_ = nullptr;
};

const char* kHeader =
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    "<PolyData>\n";
const char* kFooter = "</Piece>\n</PolyData>\n</VTKFile>\n";

void piece(AtomicFile& f, long long points, long long verts, long long lines, long long polys) {
  f.put("<Piece NumberOfPoints=\"");
  f.num(points);
  f.put("\" NumberOfVerts=\"");
  f.num(verts);
  f.put("\" NumberOfLines=\"");
  f.num(lines);
  f.put("\" NumberOfStrips=\"0\" NumberOfPolys=\"");
  f.num(polys);
  f.put("\">\n");
}

void open_array(AtomicFile& f, const char* type, const char* name, int components) {
  f.put("<DataArray type=\"");
  f.put(type);
  f.put("\"");
  if (name) {
    f.put(" Name=\"");
    f.put(name);
    f.put("\"");
  }
  if (components != 1) {
    f.put(" NumberOfComponents=\"");
    f.num(components);
    f.put("\"");
  }
  f.put(" format=\"ascii\">\n");
}
void close_array(AtomicFile& f) {
  f.put("\n</DataArray>\n");
}

// Points: n positions (null: zeros).
void points(AtomicFile& f, const Vec3* p, long long n) {
  f.put("<Points>\n");
  open_array(f, "Float64", "Points", 3);
  for (long long k = 0; k < n; ++k) {
    const Vec3 v = p ? p[k] : Vec3{};
    f.real(v.x);
    f.put(" ");
    f.real(v.y);
    f.put(" ");
    f.real(v.z);
    f.sep(static_cast<size_t>(k));
  }
  close_array(f);
  f.put("</Points>\n");
}

// A scalar array of n values a(k).
template <class Get>
void scalars(AtomicFile& f, const char* type, const char* name, long long n, Get a) {
  open_array(f, type, name, 1);
  for (long long k = 0; k < n; ++k) {
    a(k);
    f.sep(static_cast<size_t>(k));
  }
  close_array(f);
}

// Cells of `per` points each, connectivity from c(cell, corner) (Verts, Lines or Polys).
template <class Conn>
void cells(AtomicFile& f, const char* tag, long long n, int per, Conn c) {
  f.put("<");
  f.put(tag);
  f.put(">\n");
  open_array(f, "Int64", "connectivity", 1);
  size_t k = 0;
  for (long long cell = 0; cell < n; ++cell)
    for (int q = 0; q < per; ++q) {
      f.num(c(cell, q));
      f.sep(k++);
    }
  close_array(f);
  open_array(f, "Int64", "offsets", 1);
  for (long long cell = 0; cell < n; ++cell) {
    f.num((cell + 1) * per);
    f.sep(static_cast<size_t>(cell));
  }
  close_array(f);
  f.put("</");
  f.put(tag);
  f.put(">\n");
}

std::string step_file(const char* kind, int step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%06d.vtp", kind, step);
  return buf;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&apos;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

}  // namespace

void write_particles_vtp(const StateView& v, const std::string& path) {
  AtomicFile f(path);
  const long long n = std::max(0, v.n_particles);
  f.put(kHeader);
  piece(f, n, n, 0, 0);
  f.put("<PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
  scalars(f, "Float64", "radius", n, [&](long long k) { f.real(v.radius ? v.radius[k] : 0.0); });
  open_array(f, "Float64", "velocity", 3);
  for (long long k = 0; k < n; ++k) {
    const Vec3 u = v.velocity ? v.velocity[k] : Vec3{};
    f.real(u.x);
    f.put(" ");
    f.real(u.y);
    f.put(" ");
    f.real(u.z);
    f.sep(static_cast<size_t>(k));
  }
  close_array(f);
  scalars(f, "Float32", "damage", n, [&](long long k) { f.real(v.damage ? v.damage[k] : 0.0f); });
  scalars(f, "Int32", "broken", n, [&](long long k) { f.num(v.broken ? v.broken[k] : 0); });
  scalars(f, "Float32", "stress", n, [&](long long k) { f.real(v.stress ? v.stress[k] : 0.0f); });
  scalars(f, "UInt8", "asleep", n,
          [&](long long k) { f.num(v.asleep ? static_cast<int>(v.asleep[k]) : 0); });
  f.put("</PointData>\n");
  points(f, v.position, n);
  cells(f, "Verts", n, 1, [](long long cell, int) { return cell; });
  f.put(kFooter);
  f.commit();
}

void write_bonds_vtp(const StateView& v, const std::string& path) {
  const long long n = std::max(0, v.n_particles);
  // Bonds that are not broken, in bond order; end points out of range are skipped.
  std::vector<int32_t> keep;
  if (v.bond_i && v.bond_j) {
    keep.reserve(static_cast<size_t>(std::max(0, v.n_bonds)));
    for (int b = 0; b < v.n_bonds; ++b) {
      if (v.bond_state && v.bond_state[b] == 2) continue;
      if (v.bond_i[b] < 0 || v.bond_i[b] >= n || v.bond_j[b] < 0 || v.bond_j[b] >= n) continue;
      keep.push_back(b);
    }
  }
  const long long nl = static_cast<long long>(keep.size());
  AtomicFile f(path);
  f.put(kHeader);
  piece(f, n, 0, nl, 0);
  f.put("<CellData Scalars=\"damage\">\n");
  scalars(f, "Float32", "damage", nl, [&](long long c) {
    f.real(v.bond_damage ? v.bond_damage[keep[static_cast<size_t>(c)]] : 0.0f);
  });
  scalars(f, "UInt8", "state", nl, [&](long long c) {
    f.num(v.bond_state ? static_cast<int>(v.bond_state[keep[static_cast<size_t>(c)]]) : 0);
  });
  scalars(f, "Int32", "bond", nl, [&](long long c) { f.num(keep[static_cast<size_t>(c)]); });
  f.put("</CellData>\n");
  points(f, v.position, n);
  cells(f, "Lines", nl, 2, [&](long long c, int q) {
    const int32_t b = keep[static_cast<size_t>(c)];
    return static_cast<long long>(q == 0 ? v.bond_i[b] : v.bond_j[b]);
  });
  f.put(kFooter);
  f.commit();
}

void write_hull_vtp(const StateView& v, const std::string& path) {
  const long long nt = v.hull_vertices ? std::max(0, v.n_triangles) : 0;
  AtomicFile f(path);
  f.put(kHeader);
  piece(f, 3 * nt, 0, 0, nt);
  f.put("<CellData Scalars=\"pressure\">\n");
  scalars(f, "Float64", "pressure", nt,
          [&](long long t) { f.real(v.triangle_pressure ? v.triangle_pressure[t] : 0.0); });
  f.put("</CellData>\n");
  points(f, v.hull_vertices, 3 * nt);
  cells(f, "Polys", nt, 3, [](long long t, int q) { return 3 * t + q; });
  f.put(kFooter);
  f.commit();
}

VtkSeries::VtkSeries(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_))
    throw VtkError(dir_ + ": cannot create the VTK output folder" +
                   (ec ? ": " + ec.message() : ""));
}

VtkSeries::~VtkSeries() {
  try {
    finish();
  } catch (...) {
  }
}

std::string VtkSeries::particles_pvd() const {
  return (std::filesystem::path(dir_) / "particles.pvd").string();
}
std::string VtkSeries::bonds_pvd() const {
  return (std::filesystem::path(dir_) / "bonds.pvd").string();
}
std::string VtkSeries::hull_pvd() const {
  return (std::filesystem::path(dir_) / "hull.pvd").string();
}

void VtkSeries::write(const StateView& v, double time) {
  const int step = steps();
  const std::filesystem::path d(dir_);
  write_particles_vtp(v, (d / step_file("particles", step)).string());
  write_bonds_vtp(v, (d / step_file("bonds", step)).string());
  const bool hull = v.n_triangles > 0 && v.hull_vertices;
  if (hull) write_hull_vtp(v, (d / step_file("hull", step)).string());
  times_.push_back(time);
  has_hull_.push_back(hull);
  write_collections();
}

void VtkSeries::finish() {
  write_collections();
}

void VtkSeries::write_collections() {
  bool any_hull = false;
  for (bool h : has_hull_) any_hull = any_hull || h;
  for (const char* kind : {"particles", "bonds", "hull"}) {
    const bool is_hull = std::strcmp(kind, "hull") == 0;
    if (is_hull && !any_hull) continue;
    AtomicFile f((std::filesystem::path(dir_) / (std::string(kind) + ".pvd")).string());
    f.put(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
        "byte_order=\"LittleEndian\">\n<Collection>\n");
    for (size_t s = 0; s < times_.size(); ++s) {
      if (is_hull && !has_hull_[s]) continue;
      char t[40];
      std::snprintf(t, sizeof t, "%.17g", times_[s]);
      f.put("<DataSet timestep=\"");
      f.put(t);
      f.put("\" group=\"\" part=\"0\" file=\"");
      f.put(xml_escape(step_file(kind, static_cast<int>(s))));
      f.put("\"/>\n");
    }
    f.put("</Collection>\n</VTKFile>\n");
    f.commit();
  }
}

}  // namespace icedem
