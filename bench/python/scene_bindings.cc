// Scenes and the collision World from Python: load_scene with the CLI's map options, and
// World's checks one at a time or batched over NumPy arrays with the GIL released.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "bench/python/bindings.h"
#include "bench/scene_options.h"
#include "geometry/diff_drive.h"
#include "geometry/world.h"
#include "method/errors.h"
#include "method/params.h"

namespace py = pybind11;

namespace planbench::python {
namespace {

using geometry::Pose2;
using geometry::Vec2;

/// "x,y[,theta]" from a sequence of numbers or a string, as --start and --goal read it.
std::string PointText(const py::handle& v) {
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  std::string text;
  for (const auto& x : v) text += (text.empty() ? "" : ",") + SettingText(x);
  return text;
}

/// The map options of load_scene, under the CLI flags' names with '_' for '-'.
bench::SceneArgs SceneArgsFrom(const std::string& scene, const py::dict& options) {
  static const std::vector<std::string> kNames = {
      "start",     "goal",    "robot_radius", "wheel_base", "max_wheel_speed",
      "tolerance", "spacing", "unknown_free", "scenario"};
  bench::SceneArgs a;
  a.scene = scene;
  for (const auto& [key, value] : options) {
    const std::string k = key.cast<std::string>();
    try {
      if (k == "start") {
        a.start = PointText(value);
      } else if (k == "goal") {
        a.goal = PointText(value);
      } else if (k == "robot_radius") {
        a.robot_radius = value.cast<double>();
      } else if (k == "wheel_base") {
        a.wheel_base = value.cast<double>();
      } else if (k == "max_wheel_speed") {
        a.max_wheel_speed = value.cast<double>();
      } else if (k == "tolerance") {
        a.tolerance = value.cast<double>();
      } else if (k == "spacing") {
        a.spacing = value.cast<double>();
      } else if (k == "unknown_free") {
        a.unknown_free = value.cast<bool>();
      } else if (k == "scenario") {
        a.scenario = value.cast<int>();
      } else {
        const std::string near = method::NearestName(k, kNames);
        std::string names;
        for (const auto& n : kNames) names += (names.empty() ? "" : ", ") + n;
        throw method::ConfigError("load_scene", 0,
                                  "unknown option '" + k + "'" +
                                      (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                      "; options: " + names);
      }
    } catch (const py::cast_error&) {
      throw method::ConfigError("load_scene", 0,
                                "option '" + k + "' has the wrong type: " +
                                    py::str(py::type::of(value)).cast<std::string>());
    }
  }
  return a;
}

py::tuple PoseTuple(const Pose2& p) { return py::make_tuple(p.x, p.y, p.theta); }

/// Rows of an N x 2 or N x 3 array (or N x `cols` when cols > 0); ValueError otherwise.
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
size_t Rows(const Array& a, const char* what, int cols_min, int cols_max) {
  if (a.ndim() != 2 || a.shape(1) < cols_min || a.shape(1) > cols_max) {
    std::ostringstream s;
    s << what << " must be an N x " << cols_min;
    if (cols_max != cols_min) s << " or N x " << cols_max;
    s << " array, not of shape (";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
    s << ")";
    throw method::ConfigError("", 0, s.str());
  }
  return static_cast<size_t>(a.shape(0));
}

Pose2 RowPose(const double* row, py::ssize_t cols) {
  return Pose2{row[0], row[1], cols > 2 ? row[2] : 0.0};
}

/// The World of a scene with its robot's kinematics.
class PyWorld {
 public:
  explicit PyWorld(ScenePtr s) : scene_(std::move(s)), model_(scene_->problem.robot.wheel_base) {}
  const geometry::World& w() const { return *scene_->world; }

  py::array_t<bool> IsValidBatch(const Array& points) const {
    const size_t n = Rows(points, "points", 2, 3);
    py::array_t<bool> out(n);
    const double* p = points.data();
    bool* o = out.mutable_data();
    const py::ssize_t c = points.shape(1);
    {
      py::gil_scoped_release release;
      for (size_t i = 0; i < n; ++i) o[i] = w().IsValid(Vec2{p[i * c], p[i * c + 1]});
    }
    return out;
  }
  py::array_t<double> ClearanceBatch(const Array& points) const {
    const size_t n = Rows(points, "points", 2, 3);
    py::array_t<double> out(n);
    const double* p = points.data();
    double* o = out.mutable_data();
    const py::ssize_t c = points.shape(1);
    {
      py::gil_scoped_release release;
      for (size_t i = 0; i < n; ++i) o[i] = w().Clearance(Vec2{p[i * c], p[i * c + 1]});
    }
    return out;
  }
  py::array_t<bool> MotionBatch(const Array& a, const Array& b) const {
    const size_t n = Rows(a, "a", 2, 3);
    if (Rows(b, "b", 2, 3) != n) throw method::ConfigError("", 0, "a and b must have as many rows");
    py::array_t<bool> out(n);
    bool* o = out.mutable_data();
    const py::ssize_t ca = a.shape(1), cb = b.shape(1);
    const double *pa = a.data(), *pb = b.data();
    {
      py::gil_scoped_release release;
      for (size_t i = 0; i < n; ++i) {
        o[i] = w().IsMotionValid(RowPose(pa + i * ca, ca), RowPose(pb + i * cb, cb));
      }
    }
    return out;
  }
  py::array_t<bool> ArcBatch(const Array& poses, const Array& wheels, double dt) const {
    const size_t n = Rows(poses, "poses", 3, 3);
    if (Rows(wheels, "wheels", 2, 2) != n) {
      throw method::ConfigError("", 0, "poses and wheels must have as many rows");
    }
    CheckDt(dt);
    py::array_t<bool> out(n);
    bool* o = out.mutable_data();
    const double *p = poses.data(), *u = wheels.data();
    {
      py::gil_scoped_release release;
      for (size_t i = 0; i < n; ++i) {
        o[i] = w().IsArcValid(RowPose(p + 3 * i, 3), {u[2 * i], u[2 * i + 1]}, dt, model_);
      }
    }
    return out;
  }
  bool IsArcValid(const Pose2& pose, double left, double right, double dt) const {
    CheckDt(dt);
    return w().IsArcValid(pose, {left, right}, dt, model_);
  }
  static void CheckDt(double dt) {
    if (!(dt >= 0 && std::isfinite(dt))) {
      throw method::ConfigError("", 0, "dt must be a finite number >= 0");
    }
  }

  ScenePtr scene_;
  geometry::DiffDriveModel model_;
};

Pose2 ToPose(const py::sequence& s) {
  if (s.size() < 2 || s.size() > 3) {
    throw method::ConfigError("", 0, "a pose is (x, y) or (x, y, theta)");
  }
  return Pose2{s[0].cast<double>(), s[1].cast<double>(), s.size() > 2 ? s[2].cast<double>() : 0.0};
}

void BindScene(py::module_& m) {
  py::class_<SceneHandle, std::shared_ptr<SceneHandle>>(m, "Scene",
                                                        "a loaded scene (planbench.load_scene)")
      .def_property_readonly("name", [](const SceneHandle& s) { return s.scene.name; })
      .def_property_readonly("source", [](const SceneHandle& s) { return s.scene.source; })
      .def_property_readonly("bounds",
                             [](const SceneHandle& s) {
                               const auto& b = s.scene.bounds;
                               return py::make_tuple(b.width(), b.height());
                             })
      .def_property_readonly("robot",
                             [](const SceneHandle& s) {
                               const auto& r = s.scene.robot;
                               py::dict d;
                               d["radius"] = r.radius;
                               d["wheel_base"] = r.wheel_base;
                               d["max_wheel_speed"] = r.max_wheel_speed;
                               return d;
                             })
      .def_property_readonly("start", [](const SceneHandle& s) { return PoseTuple(s.scene.start); })
      .def_property_readonly(
          "goal",
          [](const SceneHandle& s) { return py::make_tuple(s.scene.goal.x, s.scene.goal.y); })
      .def_property_readonly("goal_tolerance",
                             [](const SceneHandle& s) { return s.scene.goal_tolerance; })
      .def_property_readonly("lattice_spacing",
                             [](const SceneHandle& s) { return s.scene.lattice_spacing; })
      .def_property_readonly("has_query", [](const SceneHandle& s) { return s.scene.has_query; })
      .def_property_readonly("num_obstacles",
                             [](const SceneHandle& s) { return s.scene.obstacles.size(); })
      .def("__repr__", [](const SceneHandle& s) {
        return "<planbench.Scene " + s.scene.name + " from " + s.scene.source + ">";
      });
}

void BindWorld(py::module_& m) {
  py::class_<PyWorld>(m, "World", "the scene's collision world (geometry::World, FCL)")
      .def(py::init<ScenePtr>(), py::arg("scene"))
      .def(
          "is_valid",
          [](const PyWorld& w, const py::sequence& p) { return w.w().IsValid(ToPose(p)); },
          py::arg("pose"), "whether the robot disc at (x, y[, theta]) is collision-free")
      .def(
          "clearance",
          [](const PyWorld& w, const py::sequence& p) { return w.w().Clearance(ToPose(p)); },
          py::arg("pose"), "signed clearance of the robot disc at (x, y[, theta])")
      .def(
          "is_motion_valid",
          [](const PyWorld& w, const py::sequence& a, const py::sequence& b) {
            return w.w().IsMotionValid(ToPose(a), ToPose(b));
          },
          py::arg("a"), py::arg("b"), "whether the straight motion a -> b is collision-free")
      .def(
          "is_arc_valid",
          [](const PyWorld& w, const py::sequence& p, const py::sequence& wheels, double dt) {
            if (wheels.size() != 2) throw method::ConfigError("", 0, "wheels is (left, right)");
            return w.IsArcValid(ToPose(p), wheels[0].cast<double>(), wheels[1].cast<double>(), dt);
          },
          py::arg("pose"), py::arg("wheels"), py::arg("dt"),
          "whether the arc driven at wheel speeds (left, right) for dt seconds is free")
      .def("is_valid_batch", &PyWorld::IsValidBatch, py::arg("points"),
           "is_valid of every row of an N x 2 or N x 3 array (GIL released)")
      .def("clearance_batch", &PyWorld::ClearanceBatch, py::arg("points"),
           "clearance of every row of an N x 2 or N x 3 array (GIL released)")
      .def("is_motion_valid_batch", &PyWorld::MotionBatch, py::arg("a"), py::arg("b"),
           "is_motion_valid of every pair of rows (GIL released)")
      .def("is_arc_valid_batch", &PyWorld::ArcBatch, py::arg("poses"), py::arg("wheels"),
           py::arg("dt"), "is_arc_valid of every row: poses N x 3, wheels N x 2 (GIL released)")
      .def_property_readonly("robot_radius", [](const PyWorld& w) { return w.w().robot_radius(); });
}

}  // namespace

ScenePtr MakeHandle(maps::Scene scene) {
  auto h = std::make_shared<SceneHandle>();
  h->scene = std::move(scene);
  h->world = h->scene.BuildWorld();
  h->problem = h->scene.MakeProblem(h->world);
  return h;
}

std::string SettingText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) return method::FormatNumber(v.cast<double>());
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string text;
    for (const auto& x : v) text += (text.empty() ? "" : ",") + SettingText(x);
    return text;
  }
  // NumPy scalars and anything else that prints as the value.
  try {
    return method::FormatNumber(v.cast<double>());
  } catch (const py::cast_error&) {
    return py::str(v).cast<std::string>();
  }
}

std::map<std::string, std::string> SettingsText(const py::dict& params) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : params) out[py::str(k).cast<std::string>()] = SettingText(v);
  return out;
}

void BindScenes(py::module_& m) {
  BindScene(m);
  BindWorld(m);
  m.def(
      "load_scene",
      [](const std::string& name, const py::kwargs& options) {
        return MakeHandle(SceneArgsFrom(name, options).Load());
      },
      py::arg("name_or_path"),
      "a built-in scene (P1, P2, P3), a planbench-scene/1 file, a ROS map_server YAML or a "
      "MovingAI .map; map options as the CLI's flags: start, goal, robot_radius, wheel_base, "
      "max_wheel_speed, tolerance, spacing, unknown_free, scenario");
  m.def("builtin_scenes", &maps::BuiltinSceneNames);
}

}  // namespace planbench::python
