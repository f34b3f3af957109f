// `import fuzzygait`: the walk from Python. A controller set (a shipped one or a folder), a terrain (a spec or a
// scene file), the body and the pace as keywords, and the walk back as numpy arrays, its files' text and its
// metrics. Errors are fuzzygait.Error (a ValueError) carrying the library's messages (file:line:column: what).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/body3d.hpp"
#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/gait/crowd.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/bvh_writer.hpp"
#include "fuzzygait/motion/metrics_json.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "fuzzygait/world/scene_json.hpp"
#include "fuzzygait/world/terrain.hpp"
#include "fuzzygait/world/terrain_spec.hpp"

namespace py = pybind11;
using namespace fuzzygait;

namespace {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The library's messages, one per line, without the last line break.
template <typename T>
T value_or_raise(Result<T> result) {
  if (result) return std::move(result).value();
  std::string text = to_string(result.errors());
  while (!text.empty() && text.back() == '\n') text.pop_back();
  throw Error(text);
}

gait::ControllerSet load_set(const std::string& name) {
  std::error_code ec;
  if (std::filesystem::is_directory(name, ec)) return value_or_raise(gait::ControllerSet::load(name));
  if (gait::ControllerSet::is_builtin(name)) return value_or_raise(gait::ControllerSet::load_builtin(name));
  throw Error(name + ": neither a shipped set (default, light, heavy) nor a folder");
}

void require_positive(const std::optional<double>& v, const char* name) {
  if (v && !(std::isfinite(*v) && *v > 0.0)) throw Error(std::string(name) + ": expected a positive number");
}

// A finished walk: the clip, its 3D body and the ground it stood on, kept for the arrays and files.
struct Walk {
  gait::WalkResult result;
  motion::AnimatedSkeleton body3d;
  std::vector<Vec2> profile;
  double speed = 0.0, step_m = 0.0, tempo = 0.0;
};

std::shared_ptr<Walk> walk(const std::string& terrain, const std::optional<std::string>& scene,
                           const std::string& controllers, std::optional<double> height, std::optional<double> speed,
                           std::optional<double> step, std::optional<double> tempo, int steps, double fps) {
  require_positive(height, "height");
  require_positive(speed, "speed");
  require_positive(step, "step");
  require_positive(tempo, "tempo");
  if (steps < 1 || steps > 100000) throw Error("steps: expected 1 to 100000, got " + std::to_string(steps));
  if (!(std::isfinite(fps) && fps >= 1.0 && fps <= 1000.0)) throw Error("fps: expected 1 to 1000 frames per second");
  if (speed && step && tempo) throw Error("speed, step, tempo: give at most two (the third follows)");
  if (scene && terrain != "flat") throw Error("give either terrain or scene, not both");
  const world::SceneDescription description =
      scene ? value_or_raise(world::read_scene_file(*scene)) : value_or_raise(world::parse_terrain_spec(terrain));
  const world::Terrain ground = value_or_raise(world::Terrain::build(description));
  const gait::ControllerSet set = load_set(controllers);
  gait::WalkSettings settings;
  settings.body = value_or_raise(body::build_segments_from_height(height.value_or(1.75)));
  settings.speed_m_per_s = speed.value_or(0.0);
  settings.step_length_m = step.value_or(0.0);
  settings.tempo_steps_per_min = tempo.value_or(0.0);
  const gait::Gait gait = value_or_raise(gait::Gait::build(settings, ground, set));
  auto out = std::make_shared<Walk>();
  {
    py::gil_scoped_release release;  // a long walk lets other Python threads run
    out->result = gait::simulate_walk(gait, {steps, fps, {}});
  }
  out->body3d = gait::build_body3d(out->result.clip, set.frontal(), gait::body3d_settings_for(gait));
  out->profile = ground.vertices_between(out->result.min_x - 0.5, out->result.max_x + 0.5);
  out->step_m = gait.step_length_m();
  out->tempo = 60.0 / gait.step_period_s();
  out->speed = out->step_m * out->tempo / 60.0;
  return out;
}

// frames x columns of doubles from a function of (frame, column).
template <typename F>
py::array_t<double> table(std::size_t rows, std::size_t columns, F&& at) {
  py::array_t<double> a({rows, columns});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < columns; ++j) m(i, j) = at(i, j);
  return a;
}

py::array_t<double> angles(const Walk& w) {
  const auto& frames = w.result.clip.frames;
  return table(frames.size(), 8, [&](std::size_t i, std::size_t j) {
    const auto& leg = frames[i].legs[j / 4];
    const double v[4] = {leg.hip_deg, leg.knee_deg, leg.ankle_deg, leg.ball_deg};
    return v[j % 4];
  });
}

py::array_t<double> points(const Walk& w) {
  const auto& frames = w.result.clip.frames;
  py::array_t<double> a({frames.size(), std::size_t{2}, std::size_t{6}, std::size_t{2}});
  auto m = a.mutable_unchecked<4>();
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (std::size_t s = 0; s < 2; ++s) {
      const auto& l = frames[i].legs[s];
      const Vec2 p[6] = {l.hip, l.knee, l.ankle, l.heel, l.ball, l.toe};
      for (std::size_t k = 0; k < 6; ++k) {
        m(i, s, k, 0) = p[k].x;
        m(i, s, k, 1) = p[k].y;
      }
    }
  return a;
}

py::array_t<double> points3d(const Walk& w) {
  const std::size_t n = w.body3d.frame_count();
  py::array_t<double> a({n, motion::kBodyPoints3d, std::size_t{3}});
  auto m = a.mutable_unchecked<3>();
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = motion::body_points_3d(w.body3d, i);
    for (std::size_t k = 0; k < p.size(); ++k) {
      m(i, k, 0) = p[k].x;
      m(i, k, 1) = p[k].y;
      m(i, k, 2) = p[k].z;
    }
  }
  return a;
}

py::array_t<bool> contacts(const Walk& w) {
  const auto& frames = w.result.clip.frames;
  py::array_t<bool> a({frames.size(), std::size_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (std::size_t s = 0; s < 2; ++s) m(i, s) = frames[i].legs[s].contact;
  return a;
}

std::string metrics_json(const Walk& w) {
  const motion::TerrainPolyline polyline(w.profile);
  return motion::format_metrics_json(motion::make_walk_report(w.result.clip, &polyline));
}

// A crowd stepped from Python: one terrain and set shared by every member, a gait per distinct height; the
// pose arrays are numpy views of the crowd's own memory (no copy), valid while the crowd lives.
class PyCrowd {
 public:
  PyCrowd(std::size_t count, const std::string& terrain, const std::string& controllers,
          const std::vector<double>& heights, std::optional<double> speed, double fps, bool random_starts,
          bool body3d)
      : terrain_(std::make_unique<world::Terrain>(value_or_raise(
            world::Terrain::build(value_or_raise(world::parse_terrain_spec(terrain)))))),
        set_(std::make_unique<gait::ControllerSet>(load_set(controllers))) {
    if (count < 1 || count > 1000000) throw Error("count: expected 1 to 1000000 characters, got " + std::to_string(count));
    if (heights.empty()) throw Error("heights: expected at least one body height");
    require_positive(speed, "speed");
    if (!(std::isfinite(fps) && fps >= 1.0 && fps <= 1000.0)) throw Error("fps: expected 1 to 1000 frames per second");
    gait::CrowdDescription d;
    for (const double h : heights) {
      gait::WalkSettings settings;
      settings.body = value_or_raise(body::build_segments_from_height(h));
      settings.speed_m_per_s = speed.value_or(0.0);
      d.gaits.push_back(value_or_raise(gait::Gait::build(settings, *terrain_, *set_)));
    }
    for (std::size_t i = 0; i < count; ++i)
      d.members.push_back({static_cast<std::uint32_t>(i % heights.size()), {random_starts && i % 5 == 4, i}});
    d.frame_time_s = 1.0 / fps;
    d.body3d = body3d;
    crowd_.emplace(value_or_raise(gait::Crowd::build(std::move(d))));
  }

  void step_frame() {
    py::gil_scoped_release release;
    crowd_->step_frame();
  }
  // The same frames stepped in a C++ loop, for the benchmark's side-by-side figure.
  void step_frames(int frames) {
    py::gil_scoped_release release;
    for (int k = 0; k < frames; ++k) crowd_->step_frame();
  }
  std::size_t size() const { return crowd_->size(); }
  double time_s() const { return crowd_->time_s(); }

  // Views: the owner (this object, through `self`) keeps the memory alive.
  py::array angles(py::object self) const {
    const auto a = crowd_->joint_angles_deg();
    return py::array_t<double>({crowd_->size(), gait::kCrowdAngles}, a.data(), self);
  }
  py::array positions(py::object self) const {
    const auto p = crowd_->positions_m();
    return py::array_t<double>({crowd_->size(), gait::kCrowdPoints, std::size_t{2}}, p.data(), self);
  }
  py::array contacts(py::object self) const {
    const auto c = crowd_->contacts();
    return py::array_t<std::uint8_t>(std::vector<std::size_t>{crowd_->size()}, c.data(), self);
  }
  py::array rotations3d(py::object self) const {
    require_3d("rotations3d");
    return py::array_t<double>({crowd_->size(), gait::kCrowdRotations3d, std::size_t{4}}, crowd_->rotations_3d().data(), self);
  }
  py::array roots3d(py::object self) const {
    require_3d("roots3d");
    return py::array_t<double>({crowd_->size(), std::size_t{3}}, crowd_->roots_3d_m().data(), self);
  }
  py::array points3d(py::object self) const {
    require_3d("points3d");
    return py::array_t<double>({crowd_->size(), gait::kCrowdPoints3d, std::size_t{3}}, crowd_->positions_3d_m().data(), self);
  }

 private:
  void require_3d(const char* what) const {
    if (!crowd_->body3d()) throw Error(std::string(what) + ": the crowd poses no 3D body; make it with body3d=True");
  }

  std::unique_ptr<world::Terrain> terrain_;
  std::unique_ptr<gait::ControllerSet> set_;
  std::optional<gait::Crowd> crowd_;
};

}  // namespace

PYBIND11_MODULE(fuzzygait, m) {
  m.doc() = "fuzzygait: procedural walking driven by fuzzy controllers an animator can read";
  py::register_exception<Error>(m, "Error", PyExc_ValueError);

  py::class_<Walk, std::shared_ptr<Walk>>(m, "Walk", "A finished walk: its frames as numpy arrays and its files' text")
      .def_property_readonly("fps", [](const Walk& w) { return w.result.clip.fps; })
      .def_property_readonly("steps_taken", [](const Walk& w) { return w.result.steps_taken; })
      .def_property_readonly("step_m", [](const Walk& w) { return w.step_m; }, "the step length walked, m")
      .def_property_readonly("tempo", [](const Walk& w) { return w.tempo; }, "steps per minute")
      .def_property_readonly("speed", [](const Walk& w) { return w.speed; }, "m/s")
      .def_property_readonly("time", [](const Walk& w) {
        return table(w.result.clip.frames.size(), 1, [&](std::size_t i, std::size_t) { return w.result.clip.frames[i].time_s; })
            .reshape({static_cast<py::ssize_t>(w.result.clip.frames.size())});
      }, "seconds, one per frame")
      .def_property_readonly("root", [](const Walk& w) {
        return table(w.result.clip.frames.size(), 2, [&](std::size_t i, std::size_t j) {
          return j == 0 ? w.result.clip.frames[i].root.x : w.result.clip.frames[i].root.y;
        });
      }, "frames x 2: the hip joint centre (x forward, y up), m")
      .def_property_readonly("angles", &angles,
                             "frames x 8: L hip, knee, ankle, ball, then R, degrees (motion.csv's conventions)")
      .def_property_readonly("points", &points, "frames x 2 (L, R) x 6 (hip, knee, ankle, heel, ball, toe) x 2 (x, y), m")
      .def_property_readonly("points3d", &points3d,
                             "frames x 22 x 3: motion3d.csv's points (point_names_3d) in x forward, y up, z right, m")
      .def_property_readonly("contacts", &contacts, "frames x 2 (L, R): the foot supports the body")
      .def("motion_csv", [](const Walk& w) { return motion::format_motion_csv(w.result.clip); }, "motion.csv's text")
      .def("motion3d_csv", [](const Walk& w) { return motion::format_motion3d_csv(w.result.clip, w.body3d); },
           "motion3d.csv's text")
      .def("bvh", [](const Walk& w) { return motion::format_bvh(w.body3d); }, "motion.bvh's text")
      .def("metrics_json", &metrics_json, "metrics.json's text");

  m.def("walk", &walk, py::arg("terrain") = "flat", py::arg("scene") = py::none(), py::arg("controllers") = "default",
        py::arg("height") = py::none(), py::arg("speed") = py::none(), py::arg("step") = py::none(),
        py::arg("tempo") = py::none(), py::arg("steps") = 12, py::arg("fps") = 60.0,
        R"(Walks a character as `fuzzygait walk` does and returns the Walk.

terrain: flat | slope:DEG | stairs:RISE:RUN:COUNT; scene: a scene JSON file instead; controllers: default,
light, heavy or a folder; height: body height in m (default 1.75); speed (m/s), step (m), tempo (steps/min):
at most two, the third follows; steps; fps. Raises fuzzygait.Error with file:line:column on bad input.)");
  py::class_<PyCrowd>(m, "Crowd", R"(Many characters stepped together, each bit for bit as it walks alone.

count characters on one terrain spec with one controller set, their bodies taken in turn from heights (m), at
speed (m/s; None: the set's default step and tempo), fps frames per second; random_starts: every fifth from a
random pose; body3d: pose every character's 3D body too (rotations3d, roots3d, points3d, as Walk's points3d and
motion.bvh's joints). angles, positions, contacts and the 3D arrays are numpy views of the crowd's pose arrays
(no copy), rewritten by every step_frame().)")
      .def(py::init<std::size_t, const std::string&, const std::string&, const std::vector<double>&,
                    std::optional<double>, double, bool, bool>(),
           py::arg("count"), py::arg("terrain") = "flat", py::arg("controllers") = "default",
           py::arg("heights") = std::vector<double>{1.75}, py::arg("speed") = py::none(), py::arg("fps") = 60.0,
           py::arg("random_starts") = false, py::arg("body3d") = false)
      .def("step_frame", &PyCrowd::step_frame, "advances every character by one frame")
      .def("step_frames", &PyCrowd::step_frames, py::arg("frames"), "step_frame() that many times, in one call")
      .def("__len__", &PyCrowd::size)
      .def_property_readonly("time", &PyCrowd::time_s, "seconds since the start")
      .def_property_readonly("angles", [](py::object self) { return self.cast<const PyCrowd&>().angles(self); },
                             "characters x 9: trunk pitch, then L and R hip, knee, ankle, ball (degrees)")
      .def_property_readonly("positions", [](py::object self) { return self.cast<const PyCrowd&>().positions(self); },
                             "characters x 13 x 2: the root, then L and R hip, knee, ankle, heel, ball, toe (x, y), m")
      .def_property_readonly("contacts", [](py::object self) { return self.cast<const PyCrowd&>().contacts(self); },
                             "characters: bit 0 the left foot supports the body, bit 1 the right")
      .def_property_readonly("rotations3d", [](py::object self) { return self.cast<const PyCrowd&>().rotations3d(self); },
                             "characters x 20 x 4: each joint's (joint_names_3d) local rotation, a quaternion x, y, z, w")
      .def_property_readonly("roots3d", [](py::object self) { return self.cast<const PyCrowd&>().roots3d(self); },
                             "characters x 3: the Hips' position (x forward, y up, z right), m")
      .def_property_readonly("points3d", [](py::object self) { return self.cast<const PyCrowd&>().points3d(self); },
                             "characters x 22 x 3: motion3d.csv's points (point_names_3d), m");

  m.def("point_names_3d", [] {
    std::vector<std::string> names;
    for (const char* n : motion::body_point_names_3d()) names.emplace_back(n);
    return names;
  }, "the names of points3d's 22 points, in order");
  m.def("joint_names_3d", [] {
    std::vector<std::string> names;
    for (const auto& joint : motion::skeleton_layout(body::from_height(1.75)).joints) names.push_back(joint.name);
    return names;
  }, "the names of the skeleton's 20 joints (motion.bvh's, Crowd.rotations3d's), parents first");
  m.def("check_controller_set", [](const std::string& name) { load_set(name); },
        "Loads a controller set (a shipped name or a folder); raises fuzzygait.Error naming every problem");
}
