// Tessellation: area error and maximum surface deviation against N for each primitive, with the
// closed forms of numerics.md §1a, and faces and time per primitive. Also the cost of the
// reference's way of emitting geometry (every vertex printed with %.12g and parsed back), emulated
// on the same mesh, as a ratio.
//   usage: tessellation_bench OUT_DIR
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "grammar/geometry/primitives.hpp"
#include "tests/bench/bench_util.hpp"

namespace {

using namespace mgf::geometry;
using namespace mgf::bench;
constexpr double kPi = std::numbers::pi;

struct Prim {
  std::string name;
  Primitive p;
  double radius;  // deviations are relative to this (rmax for the torus)
  double area_c;  // leading constant of the area error -c/N² (0: use the exact form)
};

double exact_area_ratio(const std::string& name, int n) {
  const double h = kPi / (4 * n);
  if (name == "cyl") return std::sin(h) / h;
  if (name == "ring") return std::sin(2 * h) / (2 * h);
  if (name == "cone") {  // r 1 -> 0.5 over L 2
    const double l = 2, dr = 0.5;
    return std::sin(h) / h * std::sqrt(l * l + dr * dr * std::cos(h) * std::cos(h)) /
           std::sqrt(l * l + dr * dr);
  }
  return 0;
}

// Distance from a point of the mesh to the true surface (local coordinates, primitives as below).
double surface_distance(const std::string& name, Vec3 p) {
  if (name == "sph") return std::fabs(1 - length(p));
  if (name == "cyl") return std::fabs(1 - std::hypot(p.x, p.y));
  if (name == "cone") {
    // p2 = origin radius 0.5, p1 = (0, 0, -2) radius 1 (local frame of the mesh: origin at p2).
    const double z = -p.z, rho = std::hypot(p.x, p.y);
    const double r = 0.5 + 0.25 * z, cos_a = 2 / std::sqrt(4 + 0.25);
    return std::fabs(r - rho) * cos_a;
  }
  if (name == "torus") {
    const double rho = std::hypot(p.x, p.y);
    return std::fabs(0.2 - std::hypot(rho - 0.8, p.z));
  }
  return 0;
}

double max_deviation(const std::string& name, const Mesh& m) {
  double dev = 0;
  const int k = 8;  // 9 points per side: includes face centres and edge midpoints
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const auto ids = m.face(f);
    std::vector<Vec3> p;
    for (auto i : ids) p.push_back(m.vertices[i]);
    if (name == "ring") {
      // Flat: only the outer boundary deviates (edge from vertex 1 to 2 of each fan triangle).
      for (int i = 0; i <= k; ++i) {
        const double t = double(i) / k;
        dev = std::fmax(dev, 1 - length((1 - t) * p[1] + t * p[2]));
      }
      continue;
    }
    for (int i = 0; i <= k; ++i)
      for (int j = 0; j <= k; ++j) {
        const double u = double(i) / k, v = double(j) / k;
        Vec3 q;
        if (p.size() == 3) {
          if (i + j > k) continue;
          q = (1 - u - v) * p[0] + u * p[1] + v * p[2];
        } else {
          q = (1 - u) * (1 - v) * p[0] + u * (1 - v) * p[1] + u * v * p[2] + (1 - u) * v * p[3];
        }
        dev = std::fmax(dev, surface_distance(name, q));
      }
  }
  return dev;
}

double deviation_model(const std::string& name, int n) {
  const double h = kPi / (4 * n);
  if (name == "sph") return std::sin(h) * std::sin(h);
  if (name == "torus") return (0.8 + 2 * 0.2) * (1 - std::cos(h)) / 1.0;
  if (name == "cone") return (1 - std::cos(h)) * 2 / std::sqrt(4.25);  // at the larger end
  return 1 - std::cos(h);
}

// The reference prints every generated vertex with 12 digits and parses it back.
double text_round_trip(const Mesh& m) {
  double sum = 0;
  char buf[32];
  for (std::size_t f = 0; f < m.face_count(); ++f)
    for (auto i : m.face(f))
      for (int k = 0; k < 3; ++k) {
        std::snprintf(buf, sizeof buf, "%.12g", m.origin[k] + m.vertices[i][k]);
        sum += std::strtod(buf, nullptr);
      }
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = out_dir(argc, argv);
  const std::vector<Prim> prims = {
      {"sph", Sphere{{0, 0, 0}, 1}, 1, 5 * kPi * kPi / 96},
      {"cyl", Cylinder{{0, 0, 0}, 1, {0, 0, 2}}, 1, kPi * kPi / 96},
      {"cone", Cone{{0, 0, -2}, 1, {0, 0, 0}, 0.5}, 1, 0},
      {"ring", Ring{{0, 0, 0}, {0, 0, 1}, 0, 1}, 1, kPi * kPi / 24},
      {"torus", Torus{{0, 0, 0}, {0, 0, 1}, 0.6, 1.0}, 1, 7 * kPi * kPi / 192}};
  const std::vector<int> ns = {1, 2, 3, 4, 5, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128};

  Csv csv(dir + "/tessellation.csv",
          "prim,N,faces,area_err,area_model,max_dev,dev_model,ns_per_prim,ns_text_round_trip");
  Table area(dir, "tessellation_area",
             {"prim", "N=1", "N=2", "N=3", "N=5 (default)", "N=8", "N=16", "N=32", "N=64", "N=128",
              "N²·err → c (closed form)"});
  Table dev(dir, "tessellation_deviation",
            {"prim", "N=1", "N=2", "N=3", "N=5 (default)", "N=8", "N=16", "N=32", "N=64", "N=128"});
  Table cost(dir, "tessellation_cost",
             {"prim", "N", "faces", "ns / primitive", "ns / face",
              "+ 12-digit text round trip (ns / face)", "ratio"});
  const std::vector<int> shown = {1, 2, 3, 5, 8, 16, 32, 64, 128};
  for (const Prim& pr : prims) {
    std::vector<std::string> arow{pr.name}, drow{pr.name};
    double last_c = 0;
    for (int n : ns) {
      const Mesh m = tessellate(pr.p, n);
      const double err = m.area() / surface_area(pr.p) - 1;
      const double exact = exact_area_ratio(pr.name, n);
      const double model = exact != 0 ? exact - 1 : -pr.area_c / (n * n);
      const double d = max_deviation(pr.name, m) / pr.radius;
      const int runs = n <= 16 ? 200 : n <= 64 ? 20 : 5;
      const auto t = min_ns_per_call({[&] {
                                        for (int r = 0; r < 10; ++r) keep(tessellate(pr.p, n));
                                      },
                                      [&] {
                                        const Mesh mm = tessellate(pr.p, n);
                                        keep(text_round_trip(mm));
                                      }},
                                     {10, 1}, runs);
      csv.row("{},{},{},{:.6e},{:.6e},{:.6e},{:.6e},{:.1f},{:.1f}", pr.name, n, m.face_count(), err,
              model, d, deviation_model(pr.name, n), t[0], t[1]);
      if (std::find(shown.begin(), shown.end(), n) != shown.end()) {
        arow.push_back(fmt::format("{:.3g} %", 100 * err));
        drow.push_back(fmt::format("{:.2g}", d));
      }
      last_c = -err * n * n;
      if (n == 1 || n == 5 || n == 16 || n == 64) {
        const double faces = static_cast<double>(m.face_count());
        cost.row({pr.name, std::to_string(n), std::to_string(m.face_count()), fixed(t[0], 0),
                  fixed(t[0] / faces, 1), fixed(t[1] / faces, 0), fixed(t[1] / t[0], 0) + "×"});
      }
    }
    arow.push_back(pr.area_c == 0 ? fmt::format("{:.5f} (exact form, no constant)", last_c)
                                  : fmt::format("{:.5f} → {:.5f}", last_c, pr.area_c));
    area.row(arow);
    dev.row(drow);
  }
  area.note(
      "Relative area error A_N/A − 1 of the inscribed mesh (always an under-estimate). The last "
      "column is N²·|error| at N = 128 against the closed-form constant c of numerics.md §1a "
      "(sphere 5π²/96, cylinder π²/96, ring π²/24, torus 7π²/192); cylinder, ring and cone follow "
      "their exact sinc forms to 1e-12 (tested).");
  dev.note(
      "Maximum distance from the true surface, sampled on a 9×9 grid per face, relative to the "
      "radius (rmax for the torus; the ring's outer boundary). Closed forms: cylinder and ring "
      "1 − cos(π/4N), sphere sin²(π/4N).");
  cost.note(
      "Minimum over interleaved runs, same process. The text round trip column emulates the "
      "reference's expansion (each emitted vertex printed with %.12g and parsed back); it is not "
      "the reference itself.");
  return 0;
}
