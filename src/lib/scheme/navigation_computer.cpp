#include "free_azimuth_ins/scheme/navigation_computer.h"

#include <cmath>
#include <stdexcept>

#include "free_azimuth_ins/config/config_error.h"
#include "free_azimuth_ins/math/attitude_integration.h"
#include "free_azimuth_ins/math/rk4.h"

namespace fai {

const char* navFormName(NavForm f) {
  switch (f) {
    case NavForm::kDirectionCosine:
      return "direction_cosine";
    case NavForm::kSeed:
      return "seed";
    case NavForm::kKnownCourse:
      return "known_course";
  }
  return "?";
}

const char* navStatusName(NavStatus s) {
  switch (s) {
    case NavStatus::kOk:
      return "ok";
    case NavStatus::kNearPole:
      return "near_pole";
    case NavStatus::kReinitialised:
      return "reinitialised";
    case NavStatus::kInvalid:
      return "invalid";
  }
  return "?";
}

void NavigationComputerSpec::validate(const std::string& prefix) const {
  requirePositive(prefix + ".H", H);
  earth.validate(prefix + ".earth");
  requireAngleRange(prefix + ".lat0_deg", lat0, -90.0, 90.0);
  requireAngleFinite(prefix + ".lon0_deg", lon0);
  requireAngleFinite(prefix + ".az0_deg", az0);
  requireAngleRange(prefix + ".pole_cap_deg", pole_cap, 0.0, 45.0);
  if (substeps < 1 || substeps > 1000)
    throw ConfigError(prefix + ".substeps", std::to_string(substeps), "must be in [1, 1000]");
}

NavigationComputer::NavigationComputer(const NavigationComputerSpec& spec, double loop_step)
    : spec_(spec), h_(loop_step), lat_(spec.lat0), lon_(spec.lon0), az_(spec.az0) {
  spec_.validate("navigation");
  requirePositive("loop step", loop_step);
  q_PtoI_ = Quaterniond(C_PtoE_level(spec_.lat0, spec_.lon0, spec_.az0));  // I = E at t = 0
  q_PtoI_.normalize();
}

Vector3d NavigationComputer::rate(const CorrectionMoments& m, double s) const {
  const Eigen::Vector2d n = m.moments.value(s);
  return Vector3d((n.x() + m.N3) / spec_.H, -(n.y() + m.N4) / spec_.H, 0.0);
}

NavigationSolution NavigationComputer::solution() const {
  NavigationSolution out;
  out.step = step_;
  out.t = step_ * h_;
  out.form = spec_.form;
  out.status = status_;
  out.valid = status_ == NavStatus::kOk || status_ == NavStatus::kReinitialised;
  const Matrix3d C_PtoE_dcm = spec_.earth.C_EtoI(out.t).transpose() * q_PtoI_.toRotationMatrix();
  if (spec_.form == NavForm::kDirectionCosine) {
    out.C_PtoE = C_PtoE_dcm;
    const GeoPosition g = latLonFromUp(C_PtoE_dcm.col(2));
    out.lat = g.lat;
    out.lon = g.lon;
    out.azimuth = azimuthOf(C_PtoE_dcm.col(1), C_PtoE_dcm.col(2));
  } else {
    out.lat = lat_;
    out.lon = wrapPi(lon_);
    out.azimuth = az_;
    out.C_PtoE = C_PtoE_level(lat_, lon_, az_);
  }
  return out;
}

NavigationSolution NavigationComputer::initial() const {
  return solution();
}

NavigationSolution NavigationComputer::update(const CorrectionMoments& m,
                                              const PlatformCourse* course) {
  if (m.step != step_)
    throw std::invalid_argument("navigation_computer: moments for step " + std::to_string(m.step) +
                                " at navigation step " + std::to_string(step_));
  const double U = spec_.earth.U;
  // (b) direction cosines, always.
  q_PtoI_ = q_PtoI_ * expQuat(magnusRotationVector(h_, [&](double s) { return rate(m, s); }));
  q_PtoI_.normalize();
  const double t1 = (step_ + 1) * h_;
  const Matrix3d C_PtoE = spec_.earth.C_EtoI(t1).transpose() * q_PtoI_.toRotationMatrix();
  const double cap = std::sin(spec_.pole_cap);

  if (spec_.form == NavForm::kSeed) {
    if (status_ == NavStatus::kNearPole) {
      // Held while inside the cap; restart from the direction cosines once out of it.
      if (std::hypot(C_PtoE(0, 2), C_PtoE(1, 2)) > cap) {
        const GeoPosition g = latLonFromUp(C_PtoE.col(2));
        lat_ = g.lat;
        lon_ = unwrapNear(g.lon, lon_);
        az_ = unwrapNear(azimuthOf(C_PtoE.col(1), C_PtoE.col(2)), az_);
        status_ = NavStatus::kReinitialised;
      }
    } else {
      status_ = NavStatus::kOk;
      // (2.56) solved for the rates, RK4.
      auto f = [&](double s, const Vector3d& y) {
        const Vector3d w = rate(m, s);
        const double ca = std::cos(y.z()), sa = std::sin(y.z()), cp = std::cos(y.x());
        const double u_cos = -w.x() * sa + w.y() * ca;  // (U + lambda') cos phi
        return Vector3d(-(w.x() * ca + w.y() * sa), u_cos / cp - U, u_cos * std::tan(y.x()));
      };
      Vector3d y(lat_, lon_, az_);
      const int n = spec_.substeps;
      const double ds = 1.0 / n, dt = h_ / n;
      for (int i = 0; i < n; ++i) {
        const double s = i * ds;
        y = rk4Step(f, y, dt, s, s + 0.5 * ds, s + ds);
      }
      if (!y.allFinite() || std::fabs(std::cos(y.x())) < cap) {
        status_ = NavStatus::kNearPole;
      } else {
        lat_ = y.x();
        lon_ = y.y();
        az_ = y.z();
      }
    }
  } else if (spec_.form == NavForm::kKnownCourse) {
    if (course == nullptr || course->step != step_)
      throw std::invalid_argument(
          "navigation_computer: the known-course form needs the course "
          "for step " +
          std::to_string(step_));
    // (2.57) and (2.60) by 3-point Gauss quadrature over the step.
    double dphi = 0.0, dlam = 0.0;
    const double H = spec_.H;
    for (int i = 0; i < 3; ++i) {
      const double s = GaussLegendre3::node[i];
      const Eigen::Vector2d n = m.moments.value(s);
      const double A = n.x() + m.N3, B = n.y() + m.N4;
      const double ae = course->azimuth.value(s).x(), ae_dot = course->azimuth.rate(s).x();
      const double ca = std::cos(ae), sa = std::sin(ae);
      const double phi_dot = -(A * ca - B * sa) / H;  // (2.57)
      const double bracket = A * sa + B * ca;
      const double mag = std::sqrt(ae_dot * ae_dot + bracket * bracket / (H * H));  // (2.60)
      const double phi_here = lat_ + dphi * s;  // for the sign only
      double sign = bracket != 0.0 ? -std::copysign(1.0, bracket) : 1.0;
      if (std::fabs(bracket / H) < 1e-3 * std::fabs(ae_dot))
        sign = std::copysign(1.0, ae_dot * std::sin(phi_here));
      dphi += GaussLegendre3::weight[i] * phi_dot * h_;
      dlam += GaussLegendre3::weight[i] * (sign * mag - U) * h_;
    }
    lat_ += dphi;
    lon_ += dlam;
    az_ = course->azimuth.value(1.0).x();
    status_ = std::fabs(std::cos(lat_)) < cap ? NavStatus::kNearPole : NavStatus::kOk;
  }
  ++step_;
  return solution();
}

}  // namespace fai
