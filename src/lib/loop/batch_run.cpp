#include "free_azimuth_ins/loop/batch_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace fai {

RunStats runBatch(const Scenario& sc, const BatchOptions& opt, SummaryInfo* info) {
  using Clock = std::chrono::steady_clock;
  std::filesystem::create_directories(opt.output_dir);
  ResultsCsv csv(opt.output_dir + "/results.csv");
  ClosedLoop loop(sc);
  RunStats stats;
  const int64_t n = sc.steps();
  const int64_t every = std::max<int64_t>(1, std::llround(sc.output_interval * sc.loop_rate));
  const auto start = Clock::now();
  auto last_print = start;
  info->setScenario(sc);
  info->mode = "library";
  for (int64_t k = 0; k <= n; ++k) {
    if (opt.stop && opt.stop->load()) {
      info->interrupted = true;
      break;
    }
    const LoopSample& s = loop.step();
    info->loop_steps = k + 1;
    if (k % every == 0 || k == n) {  // the summary is over the rows, as the ROS monitor's
      stats.add(s.errors, s.nav, s.platform);
      csv.write(makeRow(s));
    }
    if (opt.progress_interval > 0 && (k & 1023) == 0) {
      const auto now = Clock::now();
      if (std::chrono::duration<double>(now - last_print).count() >= opt.progress_interval) {
        last_print = now;
        const double wall = std::chrono::duration<double>(now - start).count();
        std::printf("t = %.0f s (%.1f%%), %.0fx real time, position error %.3g m\n", s.truth.t,
                    100.0 * double(k) / double(n), s.truth.t / wall, s.errors.position_error);
        std::fflush(stdout);
        csv.flush();
      }
    }
  }
  info->wall_time = std::chrono::duration<double>(Clock::now() - start).count();
  csv.flush();
  writeSummary(opt.output_dir + "/summary.yaml", *info, stats);
  return stats;
}

}  // namespace fai
