// The compiled systems' Python module, systems._drake_systems: C++
// LeafSystem<double>s built against the installed pydrake's libdrake.so
// (their Python faces are in systems/compiled.py). One translation unit
// for every system: the Drake headers are parsed once.
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "contact_force_on_body.h"
#include "cumulative_impedance_estimator.h"
#include "gravity_compensation.h"
#include "hybrid_controller.h"
#include "plane_hybrid_controller.h"
#include "numpy_linalg.h"
#include "plane_impedance_estimator.h"
#include "point_mass_plant.h"
#include "protective_stop_monitor.h"
#include "reference_loop.h"
#include "speedl_sampler.h"
#include "tared_wrist_force.h"
#include "thresholded_force_sensor.h"
#include "tool_frame_state.h"

namespace py = pybind11;
using drake::systems::LeafSystem;

namespace impedance {
namespace {

ZeroOrderHold ToHold(const std::array<double, 6>& m) {
  return {m[0], m[1], m[2], m[3], m[4], m[5]};
}

std::array<double, 3> Row3(const std::vector<double>& x, const char* name) {
  if (x.size() != 3) throw std::invalid_argument(std::string(name) + " must have 3 entries");
  return {x[0], x[1], x[2]};
}

// RunReferenceLoop on numpy arrays; returns the final [p, v].
std::vector<double> ReferenceLoop(const std::vector<std::vector<double>>& gains,
                                  const Eigen::MatrixXd& c, const Eigen::MatrixXd& c1,
                                  const Eigen::MatrixXd& c2, double dt, double mass,
                                  double beta, long steps, std::vector<double> p,
                                  std::vector<double> v) {
  LoopGains g{};
  double* fields[] = {g.k, g.b, g.pe, g.kp1, g.kd, g.kp2, g.bf, g.lam, g.bvmax, g.fd};
  if (gains.size() != 10 || p.size() != 3 || v.size() != 3) {
    throw std::invalid_argument("reference_loop: 10 gain vectors, p and v of 3 entries");
  }
  for (int j = 0; j < 10; ++j) {
    const auto row = Row3(gains[j], "each gain vector");
    std::copy(row.begin(), row.end(), fields[j]);
  }
  const int degree = static_cast<int>(c.cols());
  if (c.rows() != 3 || c1.rows() != 3 || c2.rows() != 3 || degree < 3 ||
      c1.cols() != degree - 1 || c2.cols() != degree - 2) {
    throw std::invalid_argument("reference_loop: coefficient arrays of shape (3, n), "
                                "(3, n - 1), (3, n - 2), n >= 3");
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMajor cr = c, c1r = c1, c2r = c2;
  {
    py::gil_scoped_release release;
    RunReferenceLoop(g, cr.data(), c1r.data(), c2r.data(), degree, dt, mass, beta, steps,
                     p.data(), v.data());
  }
  p.insert(p.end(), v.begin(), v.end());
  return p;
}

}  // namespace
}  // namespace impedance

PYBIND11_MODULE(_drake_systems, m) {
  using namespace impedance;
  m.doc() = "C++ LeafSystems of the impedance-estimation loop (systems/compiled.py).";
  m.attr("DRAKE_HEADERS_VERSION") = DRAKE_HEADERS_VERSION;
  py::module::import("pydrake.symbolic");
  py::module::import("pydrake.systems.framework");
  py::module::import("pydrake.multibody.plant");
  if (!InitializeCumulativeArithmetic()) throw py::error_already_set();
  // The estimator's arithmetic fails as Python's float arithmetic does.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FloatError& e) {
      if (e.erange()) {
        errno = ERANGE;
        PyErr_SetFromErrno(e.type());
      } else {
        PyErr_SetString(e.type(), e.what());
      }
    }
  });

  py::class_<PointMassPlant, LeafSystem<double>>(m, "PointMassPlant", py::dynamic_attr())
      .def(py::init([](const std::vector<double>& stiffness, const std::vector<double>& damping,
                       const std::vector<double>& surface_position, double mass,
                       const std::vector<double>& viscous_friction,
                       const std::vector<double>& initial_position,
                       const std::vector<double>& initial_velocity, double time_step,
                       const std::array<std::array<double, 6>, 3>& pressing,
                       const std::array<std::array<double, 6>, 3>& free,
                       const std::array<std::array<drake::symbolic::Variable, 3>, 3>& variables,
                       const std::array<std::array<drake::symbolic::Expression, 2>, 3>& next) {
             std::array<AxisExpressions, 3> crossing;
             for (int i = 0; i < 3; ++i) {
               crossing[i] = {variables[i][0], variables[i][1], variables[i][2], next[i][0],
                              next[i][1]};
             }
             return std::make_unique<PointMassPlant>(
                 Row3(stiffness, "stiffness"), Row3(damping, "damping"),
                 Row3(surface_position, "surface_position"), mass,
                 Row3(viscous_friction, "viscous_friction"),
                 Row3(initial_position, "initial_position"),
                 Row3(initial_velocity, "initial_velocity"), time_step,
                 std::array<ZeroOrderHold, 3>{ToHold(pressing[0]), ToHold(pressing[1]),
                                              ToHold(pressing[2])},
                 std::array<ZeroOrderHold, 3>{ToHold(free[0]), ToHold(free[1]),
                                              ToHold(free[2])},
                 crossing);
           }),
           py::arg("stiffness"), py::arg("damping"), py::arg("surface_position"),
           py::arg("mass"), py::arg("viscous_friction"), py::arg("initial_position"),
           py::arg("initial_velocity"), py::arg("time_step"), py::arg("pressing"),
           py::arg("free"), py::arg("variables"), py::arg("next"))
      .def("initialize_context", &PointMassPlant::initialize_context, py::arg("context"))
      .def_property_readonly("time_step", &PointMassPlant::time_step)
      .def_property_readonly("mass", &PointMassPlant::mass)
      .def_property_readonly("stiffness", &PointMassPlant::stiffness)
      .def_property_readonly("damping", &PointMassPlant::damping)
      .def_property_readonly("surface_position", &PointMassPlant::surface_position)
      .def_property_readonly("viscous_friction", &PointMassPlant::viscous_friction);

  py::class_<ThresholdedForceSensor, LeafSystem<double>>(m, "ThresholdedForceSensor",
                                                      py::dynamic_attr())
      .def(py::init<const Eigen::VectorXd&, double, double, double, int, bool, bool,
                    ThresholdedForceSensor::Draws, long>(),
           py::arg("parameters"), py::arg("period"), py::arg("offset"), py::arg("alpha"),
           py::arg("delay_samples"), py::arg("nan_dropouts"), py::arg("stateful"),
           py::arg("draws"), py::arg("block"))
      .def_property_readonly("period", &ThresholdedForceSensor::period)
      .def_property_readonly("stateful", &ThresholdedForceSensor::stateful);
  m.attr("SENSOR_PARAMETER_FIELDS") = SensorParameterFields();
  m.attr("SENSOR_STATE_FIELDS") = SensorStateFields();

  py::class_<HybridController, LeafSystem<double>>(m, "HybridController", py::dynamic_attr())
      .def(py::init<const Eigen::VectorXd&, const Eigen::VectorXd&, double, double,
                    const Eigen::VectorXd&, HybridController::AxisGains>(),
           py::arg("gains"), py::arg("schedule"), py::arg("period"), py::arg("offset"),
           py::arg("initial_state"), py::arg("axis_gains"))
      .def_property_readonly("period", &HybridController::period);
  m.attr("CONTROLLER_PARAMETER_FIELDS") = ControllerParameterFields();
  m.attr("SCHEDULE_PARAMETER_FIELDS") = ScheduleParameterFields();
  m.attr("CONTROLLER_STATE_FIELDS") = ControllerStateFields();

  py::class_<PlaneHybridController, LeafSystem<double>>(m, "PlaneHybridController",
                                                        py::dynamic_attr())
      .def(py::init([](double mass, double kp1, double kd, double kp2, double bf, double lam,
                       double bv_max, double period, bool implicit_damping,
                       const std::array<double, 3>& initial_velocity, double offset) {
             return std::make_unique<PlaneHybridController>(
                 PlaneHybridController::Gains{mass, kp1, kd, kp2, bf, lam, bv_max}, period,
                 implicit_damping, initial_velocity, offset);
           }),
           py::arg("mass"), py::arg("kp1"), py::arg("kd"), py::arg("kp2"), py::arg("bf"),
           py::arg("lam"), py::arg("bv_max"), py::arg("period"), py::arg("implicit_damping"),
           py::arg("initial_velocity"), py::arg("offset"));

  py::class_<ProtectiveStopMonitor, LeafSystem<double>>(m, "ProtectiveStopMonitor",
                                                        py::dynamic_attr())
      .def(py::init<const Eigen::VectorXd&, double, double, const std::vector<int>&>(),
           py::arg("limits"), py::arg("period"), py::arg("offset"), py::arg("axes"))
      .def_property_readonly("axes", &ProtectiveStopMonitor::axes);
  m.attr("MONITOR_STATE_FIELDS") = MonitorStateFields();
  m.attr("MONITOR_PARAMETER_FIELDS") = MonitorParameterFields();

  py::class_<CumulativeImpedanceEstimator, LeafSystem<double>>(
      m, "CumulativeImpedanceEstimator", py::dynamic_attr())
      .def(py::init<double, double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                    const Eigen::VectorXd&, int, double>(),
           py::arg("period"), py::arg("offset"), py::arg("initial_stiffness"),
           py::arg("initial_damping"), py::arg("parameters"), py::arg("window_size"),
           py::arg("min_stiffness"))
      .def_property_readonly("min_stiffness", &CumulativeImpedanceEstimator::min_stiffness);
  {
    // The estimator's layouts and constants, as systems._cumulative carries them.
    auto layouts = m.def_submodule("cumulative", "The cumulative estimator's layouts.");
    if (cumulative_c::cumulative_add_layouts(layouts.ptr()) < 0) throw py::error_already_set();
  }

  py::class_<NumpyLinalg, std::shared_ptr<NumpyLinalg>>(
      m, "NumpyLinalg", "numpy's BLAS and LAPACK calls (numpy_linalg.h), from its library.")
      .def(py::init<const std::string&>(), py::arg("library"));

  py::class_<ToolFrameState, LeafSystem<double>>(m, "ToolFrameState", py::dynamic_attr())
      .def(py::init([](int body, const Eigen::VectorXd& parameters,
                       std::shared_ptr<NumpyLinalg> linalg) {
             return std::make_unique<ToolFrameState>(body, parameters, std::move(linalg));
           }),
           py::arg("body"), py::arg("parameters"), py::arg("linalg"));

  py::class_<TaredWristForce, LeafSystem<double>>(m, "TaredWristForce", py::dynamic_attr())
      .def(py::init([](int joint, int body, const Eigen::Matrix3d& R_BJc,
                       const Eigen::VectorXd& parameters, std::shared_ptr<NumpyLinalg> linalg) {
             return std::make_unique<TaredWristForce>(joint, body, R_BJc, parameters,
                                                      std::move(linalg));
           }),
           py::arg("joint"), py::arg("body"), py::arg("R_BJc"), py::arg("parameters"),
           py::arg("linalg"));

  py::class_<SpeedlSampler, LeafSystem<double>>(m, "SpeedlSampler", py::dynamic_attr())
      .def(py::init([](const drake::multibody::MultibodyPlant<double>* plant, int instance,
                       int frame, const Eigen::VectorXd& R_AW, const Eigen::VectorXd& q0,
                       double period, double offset, const Eigen::VectorXd& parameters,
                       const Eigen::VectorXd& initial_state, const std::vector<int>& columns,
                       bool translational, std::shared_ptr<NumpyLinalg> linalg) {
             return std::make_unique<SpeedlSampler>(plant, instance, frame, R_AW, q0, period,
                                                    offset, parameters, initial_state,
                                                    columns, translational, std::move(linalg));
           }),
           py::arg("plant"), py::arg("instance"), py::arg("frame"), py::arg("R_AW"),
           py::arg("q0"), py::arg("period"), py::arg("offset"), py::arg("parameters"),
           py::arg("initial_state"), py::arg("columns"), py::arg("translational"),
           py::arg("linalg"), py::keep_alive<1, 2>());

  py::class_<GravityCompensation, LeafSystem<double>>(m, "GravityCompensation",
                                                      py::dynamic_attr())
      .def(py::init<const drake::multibody::MultibodyPlant<double>*, int,
                    const Eigen::VectorXd&, double, double>(),
           py::arg("plant"), py::arg("instance"), py::arg("q0"), py::arg("period"),
           py::arg("offset"), py::keep_alive<1, 2>());

  py::class_<ContactForceOnBody, LeafSystem<double>>(m, "ContactForceOnBody",
                                                     py::dynamic_attr())
      .def(py::init<int, const std::vector<drake::geometry::GeometryId>&>(), py::arg("body"),
           py::arg("geometries"));
  py::class_<PlaneImpedanceEstimator, LeafSystem<double>>(m, "PlaneImpedanceEstimator",
                                                          py::dynamic_attr())
      .def(py::init([](double period, double offset, const Eigen::VectorXd& initial_stiffness,
                       const Eigen::VectorXd& initial_damping,
                       const Eigen::VectorXd& parameters, int window_size, double min_stiffness,
                       const std::array<double, 3>& initial_normal, double min_slide_speed,
                       double min_slide, double max_normal_std, double forgetting_time,
                       double force_bias_std, bool hold_plane, bool change_test,
                       double hold_normal_std) {
             return std::make_unique<PlaneImpedanceEstimator>(
                 period, offset, initial_stiffness, initial_damping, parameters, window_size,
                 min_stiffness,
                 PlaneImpedanceEstimator::Settings{initial_normal, min_slide_speed, min_slide,
                                                   max_normal_std, forgetting_time,
                                                   force_bias_std, hold_plane, change_test,
                                                   hold_normal_std});
           }),
           py::arg("period"), py::arg("offset"), py::arg("initial_stiffness"),
           py::arg("initial_damping"), py::arg("parameters"), py::arg("window_size"),
           py::arg("min_stiffness"), py::arg("initial_normal"), py::arg("min_slide_speed"),
           py::arg("min_slide"), py::arg("max_normal_std"), py::arg("forgetting_time"),
           py::arg("force_bias_std"), py::arg("hold_plane"), py::arg("change_test"),
           py::arg("hold_normal_std"))
      .def_property_readonly("min_stiffness", &PlaneImpedanceEstimator::min_stiffness)
      .def_property_readonly("forgetting", &PlaneImpedanceEstimator::forgetting)
      .def_property_readonly("impact_samples", &PlaneImpedanceEstimator::impact_samples)
      .def_property_readonly("hold_normal_std", [](const PlaneImpedanceEstimator& e) {
        return e.settings().hold_normal_std;
      });
  m.attr("PLANE_LAYOUT") = PlaneLayoutFields();

  m.def("reference_loop", &ReferenceLoop, py::arg("gains"), py::arg("c"), py::arg("c1"),
        py::arg("c2"), py::arg("dt"), py::arg("mass"), py::arg("beta"), py::arg("steps"),
        py::arg("p"), py::arg("v"),
        "The benchmark's point-mass loop as a plain C++ loop (reference_loop.h); "
        "returns the final [p, v].");
}
