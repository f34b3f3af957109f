#pragma once
// A reader of motion3d.csv and ground.obj written for the tests, independent of the library's writers
// (only the file formats of DESIGN.md are shared), and the physical checks an outside reader would make
// from those two files alone: planted feet that neither slide nor turn, no point of the body in the
// ground, supporting soles on it, swing clearance, and the swinging foot kept off the other leg.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace fuzzygait::testing {

struct P3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
inline P3 operator-(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline P3 operator+(P3 a, P3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline P3 operator*(P3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(P3 a) { return std::sqrt(dot(a, a)); }

// DESIGN.md's order of motion3d.csv's points.
inline const std::array<std::string, 22>& point_names_3d() {
  static const std::array<std::string, 22> names = {
      "pelvis", "L_hip", "L_knee", "L_ankle", "L_heel", "L_ball", "L_toe", "R_hip", "R_knee", "R_ankle", "R_heel",
      "R_ball", "R_toe", "chest", "neck", "head", "L_shoulder", "L_elbow", "L_wrist", "R_shoulder", "R_elbow",
      "R_wrist"};
  return names;
}
inline std::size_t point_index(const std::string& name) {
  const auto& n = point_names_3d();
  return static_cast<std::size_t>(std::find(n.begin(), n.end(), name) - n.begin());
}

struct Frame3d {
  double time_s = 0.0;
  std::array<P3, 22> points;
  std::array<bool, 2> contact{};
};

struct Motion3d {
  std::string header;
  std::vector<Frame3d> frames;
  std::string problem;  // empty when the file read as DESIGN.md describes it
};

inline Motion3d read_motion3d(const std::string& path) {
  Motion3d m;
  std::ifstream in(path);
  if (!std::getline(in, m.header)) {
    m.problem = path + ": empty";
    return m;
  }
  std::string line;
  for (int row = 2; std::getline(in, line); ++row) {
    std::vector<double> values;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) values.push_back(std::stod(cell));
    if (values.size() != 2 + 22 * 3 + 2) {
      m.problem = path + ":" + std::to_string(row) + ": " + std::to_string(values.size()) + " columns";
      return m;
    }
    Frame3d f;
    f.time_s = values[1];
    for (std::size_t p = 0; p < 22; ++p) f.points[p] = {values[2 + 3 * p], values[3 + 3 * p], values[4 + 3 * p]};
    f.contact = {values[68] != 0.0, values[69] != 0.0};
    m.frames.push_back(f);
  }
  return m;
}

struct Ground {
  std::vector<P3> vertices;
  std::vector<std::array<std::size_t, 3>> triangles;  // 0-based
  std::string problem;

  // The highest triangle above or below (x, z), as a ray straight down from the sky meets it; NaN where
  // no triangle covers the point.
  double height_at(double x, double z) const { return hit(x, z).y; }
  // That triangle's upward unit normal ((0, 1, 0) where none covers the point).
  P3 normal_at(double x, double z) const { return hit(x, z).normal; }

  struct Hit {
    double y = std::numeric_limits<double>::quiet_NaN();
    P3 normal{0, 1, 0};
  };
  Hit hit(double x, double z) const {
    Hit best;
    for (const auto& t : triangles) {
      const P3 a = vertices[t[0]], b = vertices[t[1]], c = vertices[t[2]];
      const double det = (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
      if (std::abs(det) < 1e-12) continue;  // vertical (a riser): no ground seen from above
      const double u = ((x - a.x) * (c.z - a.z) - (c.x - a.x) * (z - a.z)) / det;
      const double v = ((b.x - a.x) * (z - a.z) - (x - a.x) * (b.z - a.z)) / det;
      if (u < -1e-9 || v < -1e-9 || u + v > 1 + 1e-9) continue;
      const double y = a.y + u * (b.y - a.y) + v * (c.y - a.y);
      if (!(best.y >= y)) {
        best.y = y;
        const P3 e1 = b - a, e2 = c - a;
        P3 n{e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
        if (n.y < 0) n = n * -1.0;
        best.normal = n * (1.0 / norm(n));
      }
    }
    return best;
  }
};

inline Ground read_ground_obj(const std::string& path) {
  Ground g;
  std::ifstream in(path);
  std::string line;
  for (int row = 1; std::getline(in, line); ++row) {
    std::stringstream words(line);
    std::string kind;
    words >> kind;
    if (kind == "v") {
      P3 p;
      words >> p.x >> p.y >> p.z;
      g.vertices.push_back(p);
    } else if (kind == "f") {
      std::array<std::size_t, 3> t{};
      for (auto& i : t) {
        long k = 0;
        words >> k;
        if (k < 1 || static_cast<std::size_t>(k) > g.vertices.size()) {
          g.problem = path + ":" + std::to_string(row) + ": face index out of range";
          return g;
        }
        i = static_cast<std::size_t>(k - 1);
      }
      g.triangles.push_back(t);
    }
  }
  if (g.triangles.empty()) g.problem = path + ": no triangles";
  return g;
}

inline double distance_to_segment(P3 p, P3 a, P3 b) {
  const P3 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + ab * t));
}

struct Checks3d {
  double max_planted_slide_m = 0.0;     // a grounded sole point of a supporting foot, from where it was grounded
  // A supporting foot's heading, from where it was planted: its heel-to-toe line in the ground's plane
  // under the ball, against the walking direction's (+x) trace in that plane; rolling over the ball on
  // ground tilted across leaves it, turning about the vertical does not.
  double max_planted_turn_deg = 0.0;
  double max_depth_m = 0.0;             // deepest point of the body below the ground
  double max_support_float_m = 0.0;     // lowest sole point of a supporting foot above the ground
  double min_swing_clearance_m = std::numeric_limits<double>::infinity();  // the middle 70 % of each swing
  double min_swing_to_other_leg_m = std::numeric_limits<double>::infinity();
  int swings = 0;
  int uncovered = 0;  // body points over no triangle of the ground
};

inline Checks3d check_files_3d(const Motion3d& m, const Ground& g, double grounded_m = 0.002) {
  Checks3d k;
  const auto pt = [](const Frame3d& f, std::size_t s, const char* name) {
    return f.points[point_index(std::string(s == 0 ? "L_" : "R_") + name)];
  };
  const auto above = [&](P3 p) { return p.y - g.height_at(p.x, p.z); };
  for (const Frame3d& f : m.frames) {
    for (const P3& p : f.points) {
      const double h = g.height_at(p.x, p.z);
      if (std::isnan(h)) {
        ++k.uncovered;
        continue;
      }
      k.max_depth_m = std::max(k.max_depth_m, h - p.y);
    }
  }
  for (std::size_t s = 0; s < 2; ++s) {
    // Sliding and turning of a supporting foot.
    std::array<bool, 3> grounded{};
    std::array<P3, 3> anchor{};
    bool planted = false;
    double heading0 = 0.0;
    for (const Frame3d& f : m.frames) {
      const std::array<P3, 3> sole = {pt(f, s, "heel"), pt(f, s, "ball"), pt(f, s, "toe")};
      if (!f.contact[s]) {
        grounded = {};
        planted = false;
        continue;
      }
      double lowest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < 3; ++i) {
        const double a = above(sole[i]);
        lowest = std::min(lowest, a);
        const bool now = std::abs(a) <= grounded_m;
        if (now && !grounded[i]) anchor[i] = sole[i];
        if (now) k.max_planted_slide_m = std::max(k.max_planted_slide_m, norm(sole[i] - anchor[i]));
        grounded[i] = now;
      }
      k.max_support_float_m = std::max(k.max_support_float_m, lowest);
      const P3 n = g.normal_at(sole[1].x, sole[1].z);
      const P3 forward = P3{1, 0, 0} - n * n.x;
      const P3 e1 = forward * (1.0 / norm(forward));
      const P3 e2{n.y * e1.z - n.z * e1.y, n.z * e1.x - n.x * e1.z, n.x * e1.y - n.y * e1.x};
      const P3 along = sole[2] - sole[0];
      const double heading = std::atan2(dot(along, e2), dot(along, e1)) * 180.0 / M_PI;
      if (!planted) heading0 = heading;
      planted = true;
      // The turn since planting, the shorter way round (a foot heading near -x crosses +-180 deg).
      k.max_planted_turn_deg = std::max(k.max_planted_turn_deg, std::abs(std::remainder(heading - heading0, 360.0)));
    }
    // Swings: the gaps between contacts, judged over their middle 70 %.
    const std::size_t other = 1 - s;
    for (std::size_t i = 1; i < m.frames.size(); ++i) {
      if (!(m.frames[i - 1].contact[s] && !m.frames[i].contact[s])) continue;
      std::size_t end = i;
      while (end < m.frames.size() && !m.frames[end].contact[s]) ++end;
      if (end == m.frames.size()) break;
      ++k.swings;
      const std::size_t n = end - i, from = i + n * 15 / 100, to = end - n * 15 / 100;
      for (std::size_t j = i; j < end; ++j) {
        const Frame3d& f = m.frames[j];
        if (j >= from && j < to) {
          for (const char* name : {"heel", "ball", "toe"})
            k.min_swing_clearance_m = std::min(k.min_swing_clearance_m, above(pt(f, s, name)));
        }
        const std::array<P3, 5> other_leg = {pt(f, other, "hip"), pt(f, other, "knee"), pt(f, other, "ankle"),
                                             pt(f, other, "heel"), pt(f, other, "toe")};
        for (const char* name : {"ankle", "heel", "ball", "toe"}) {
          const P3 p = pt(f, s, name);
          for (std::size_t q = 0; q + 1 < other_leg.size(); ++q)
            k.min_swing_to_other_leg_m =
                std::min(k.min_swing_to_other_leg_m, distance_to_segment(p, other_leg[q], other_leg[q + 1]));
        }
      }
      i = end;
    }
  }
  return k;
}

}  // namespace fuzzygait::testing

namespace fuzzygait::testing {

// The frontal and transverse angles people's gait labs report (Schwartz 2008's conventions), from the
// points of one frame: pelvis obliquity (+ the left side up) and rotation (+ the left side forward) from the
// hip joint centres; hip adduction (+ the knee toward the midline) of the thigh in the pelvis's frontal
// plane; foot progression (+ toes in) of the heel-to-toe line from the walking direction (+x).
struct FrontalAngles {
  double obliquity_left = 0.0, rotation_left = 0.0;
  std::array<double, 2> adduction{}, progression{};
  std::array<double, 2> shoulder_flexion{}, thigh_flexion{};  // the upper arm and thigh forward of vertical
};

inline FrontalAngles frontal_angles(const Frame3d& f) {
  const auto at = [&f](const char* name) { return f.points[point_index(name)]; };
  const double deg = 180.0 / M_PI;
  FrontalAngles a;
  const P3 lh = at("L_hip"), rh = at("R_hip"), across = rh - lh;
  a.obliquity_left = std::asin((lh.y - rh.y) / norm(across)) * deg;
  a.rotation_left = std::atan2(lh.x - rh.x, rh.z - lh.z) * deg;
  const P3 l = across * (1.0 / norm(across));
  P3 up = P3{0, 1, 0} - l * l.y;
  up = up * (1.0 / norm(up));
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "L_" : "R_";
    const P3 thigh = at((s + "knee").c_str()) - at((s + "hip").c_str());
    const double toward_midline = side == 0 ? dot(thigh, l) : -dot(thigh, l);
    a.adduction[side] = std::atan2(toward_midline, -dot(thigh, up)) * deg;
    const P3 foot = at((s + "toe").c_str()) - at((s + "heel").c_str());
    a.progression[side] = std::atan2(side == 0 ? foot.z : -foot.z, foot.x) * deg;
    const P3 arm = at((s + "elbow").c_str()) - at((s + "shoulder").c_str());
    a.shoulder_flexion[side] = std::atan2(arm.x, -arm.y) * deg;
    a.thigh_flexion[side] = std::atan2(thigh.x, -thigh.y) * deg;
  }
  return a;
}

// One side's cycle-normalized mean of `value` over its full strides (heel strike to heel strike), sampled
// every 2 % (51 values); empty without a full stride. skip: strides left out at the start (from standing).
inline std::vector<double> cycle_mean(const Motion3d& m, int side, const std::vector<double>& value, int skip = 1) {
  std::vector<std::size_t> strikes;
  for (std::size_t i = 1; i < m.frames.size(); ++i)
    if (m.frames[i].contact[side] && !m.frames[i - 1].contact[side]) strikes.push_back(i);
  std::vector<double> mean(51, 0.0);
  int strides = 0;
  for (std::size_t k = static_cast<std::size_t>(skip); k + 1 < strikes.size(); ++k, ++strides) {
    const std::size_t a = strikes[k], b = strikes[k + 1];
    const double t0 = m.frames[a].time_s, t1 = m.frames[b].time_s;
    std::size_t i = a;
    for (int p = 0; p <= 50; ++p) {
      const double t = t0 + (t1 - t0) * p / 50.0;
      while (i + 1 < b && m.frames[i + 1].time_s <= t) ++i;
      const double ta = m.frames[i].time_s, tb = m.frames[i + 1].time_s;
      const double u = tb > ta ? std::clamp((t - ta) / (tb - ta), 0.0, 1.0) : 0.0;
      mean[static_cast<std::size_t>(p)] += value[i] + u * (value[i + 1] - value[i]);
    }
  }
  if (strides == 0) return {};
  for (double& v : mean) v /= strides;
  return mean;
}

inline double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

}  // namespace fuzzygait::testing
