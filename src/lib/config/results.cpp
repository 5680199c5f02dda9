#include "free_azimuth_ins/config/results.h"

#include <cmath>
#include <stdexcept>

namespace fai {

namespace {
constexpr double kRad2Deg = 180.0 / M_PI;
}

ResultRow makeRow(const LoopSample& s) {
  ResultRow r;
  r.t = s.truth.t;
  r.lat_true = s.errors.lat_true;
  r.lon_true = s.errors.lon_true;
  r.lat_nav = s.nav.lat;
  r.lon_nav = s.nav.lon;
  r.azimuth_true = s.errors.azimuth_true;
  r.azimuth_nav = s.nav.azimuth;
  r.pos_error = s.errors.position_error;
  r.tilt = s.errors.tilt;
  r.alpha = s.errors.alpha;
  r.beta = s.errors.beta;
  r.theta = s.pendulums.theta;
  r.psi = s.pendulums.psi;
  r.N12 = s.moments.N12;
  r.N34 = s.moments.N34;
  r.heading = s.truth.state.heading;
  r.speed = s.truth.state.speed;
  r.nav_valid = s.nav.valid;
  r.gimbal = s.platform.gimbal;
  r.precession = s.platform.precession;
  return r;
}

void RunStats::add(const NavigationErrors& e, const NavigationSolution& nav,
                   const PlatformState& p) {
  ++samples;
  t_end = e.t;
  if (e.position_error > max_pos_error) {
    max_pos_error = e.position_error;
    max_pos_error_t = e.t;
  }
  final_pos_error = e.position_error;
  max_tilt = std::max(max_tilt, e.tilt);
  final_tilt = e.tilt;
  max_azimuth_error = std::max(max_azimuth_error, std::fabs(e.azimuth_error));
  if (!nav.valid)
    ++nav_invalid_steps;
  if (p.gimbal_lock_warning)
    ++gimbal_lock_warning_steps;
  if (p.motor_saturated)
    ++motor_saturated_steps;
}

const char* ResultsCsv::header() {
  return "t,lat_true_deg,lon_true_deg,lat_nav_deg,lon_nav_deg,azimuth_true_deg,azimuth_nav_deg,"
         "pos_error_m,tilt_rad,alpha_rad,beta_rad,theta_rad,psi_rad,N12,N34,heading_true_deg,"
         "speed_mps,nav_valid,gimbal_outer_deg,gimbal_middle_deg,gimbal_inner_deg,delta_deg,"
         "gamma_deg,epsilon_deg";
}

ResultsCsv::ResultsCsv(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_)
    throw std::runtime_error("cannot write " + path);
  std::fprintf(f_, "%s\n", header());
}

ResultsCsv::~ResultsCsv() {
  if (f_)
    std::fclose(f_);
}

void ResultsCsv::flush() {
  std::fflush(f_);
}

void ResultsCsv::write(const ResultRow& r) {
  const double d = kRad2Deg;
  // %.17g round-trips doubles, so equal runs give byte-identical files.
  std::fprintf(f_,
               "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
               "%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
               r.t, r.lat_true * d, r.lon_true * d, r.lat_nav * d, r.lon_nav * d,
               r.azimuth_true * d, r.azimuth_nav * d, r.pos_error, r.tilt, r.alpha, r.beta, r.theta,
               r.psi, r.N12, r.N34, r.heading * d, r.speed, r.nav_valid ? 1 : 0, r.gimbal.x() * d,
               r.gimbal.y() * d, r.gimbal.z() * d, r.precession.x() * d, r.precession.y() * d,
               r.precession.z() * d);
}

void writeSummary(const std::string& path, const SummaryInfo& info, const RunStats& s) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
    throw std::runtime_error("cannot write " + path);
  const double sim = s.t_end;
  std::fprintf(f, "# free_azimuth_ins run summary\n");
  std::fprintf(f, "scenario: \"%s\"\n", info.scenario.c_str());
  std::fprintf(f, "mode: %s\n", info.mode.c_str());
  std::fprintf(f, "interrupted: %s\n", info.interrupted ? "true" : "false");
  std::fprintf(f, "duration_s: %.17g\n", info.duration);
  std::fprintf(f, "simulated_s: %.17g\n", sim);
  std::fprintf(f, "loop_rate_hz: %.17g\n", info.loop_rate);
  std::fprintf(f, "steps: %lld\n", static_cast<long long>(info.loop_steps));
  std::fprintf(f, "samples: %lld\n", static_cast<long long>(s.samples));
  std::fprintf(f, "max_position_error_m: %.17g\n", s.max_pos_error);
  std::fprintf(f, "max_position_error_at_s: %.17g\n", s.max_pos_error_t);
  std::fprintf(f, "final_position_error_m: %.17g\n", s.final_pos_error);
  std::fprintf(f, "max_tilt_rad: %.17g\n", s.max_tilt);
  std::fprintf(f, "final_tilt_rad: %.17g\n", s.final_tilt);
  std::fprintf(f, "max_azimuth_error_rad: %.17g\n", s.max_azimuth_error);
  std::fprintf(f, "nav_invalid_samples: %lld\n", static_cast<long long>(s.nav_invalid_steps));
  std::fprintf(f, "gimbal_lock_warning_samples: %lld\n",
               static_cast<long long>(s.gimbal_lock_warning_steps));
  std::fprintf(f, "motor_saturated_samples: %lld\n",
               static_cast<long long>(s.motor_saturated_steps));
  std::fprintf(f, "wall_time_s: %.6f\n", info.wall_time);
  std::fprintf(f, "realtime_factor: %.6g\n", info.wall_time > 0 ? sim / info.wall_time : 0.0);
  std::fprintf(f, "steps_per_second: %.6g\n",
               info.wall_time > 0 ? double(info.loop_steps) / info.wall_time : 0.0);
  if (!info.note.empty())
    std::fprintf(f, "note: \"%s\"\n", info.note.c_str());
  std::fclose(f);
}

}  // namespace fai
