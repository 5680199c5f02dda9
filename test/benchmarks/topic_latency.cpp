// topic_latency pong | ping <round trips>
// The machine's own roscpp topic latency between two processes, with a message of the size the
// suite sends (PlatformState), TCP_NODELAY, and plain roscpp delivery (the spinner's queue).
// ping prints the one-way latency (half the round trip): median and mean, in microseconds.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include <free_azimuth_ins/PlatformState.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

using free_azimuth_ins::PlatformState;

int main(int argc, char** argv) {
  if (argc < 2 || (std::strcmp(argv[1], "ping") != 0 && std::strcmp(argv[1], "pong") != 0)) {
    std::fprintf(stderr, "usage: topic_latency pong | ping <round trips>\n");
    return 2;
  }
  const bool ping = std::strcmp(argv[1], "ping") == 0;
  ros::init(argc, argv, ping ? "latency_ping" : "latency_pong");
  ros::NodeHandle nh;
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  if (!ping) {
    ros::Publisher out = nh.advertise<PlatformState>("/latency/pong", 10);
    ros::Subscriber in = nh.subscribe<PlatformState>(
        "/latency/ping", 10, [&](const PlatformState::ConstPtr& m) { out.publish(m); },
        ros::VoidConstPtr(), hints);
    ros::spin();
    return 0;
  }
  const int n = argc > 2 ? std::atoi(argv[2]) : 5000;
  ros::Publisher out = nh.advertise<PlatformState>("/latency/ping", 10);
  int got = 0;
  ros::Subscriber in = nh.subscribe<PlatformState>(
      "/latency/pong", 10, [&](const PlatformState::ConstPtr&) { ++got; }, ros::VoidConstPtr(),
      hints);
  while (ros::ok() && (out.getNumSubscribers() < 1 || in.getNumPublishers() < 1))
    ros::WallDuration(0.01).sleep();
  ros::WallDuration(0.5).sleep();
  std::vector<double> rtt;
  boost::shared_ptr<PlatformState> m(new PlatformState);
  m->q_PtoI.w = 1.0;
  for (int i = 0; i < n + 200 && ros::ok(); ++i) {  // the first 200 warm up
    const int before = got;
    const auto t0 = std::chrono::steady_clock::now();
    out.publish(m);
    while (got == before && ros::ok())
      ros::getGlobalCallbackQueue()->callAvailable();
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    if (i >= 200)
      rtt.push_back(us);
  }
  std::sort(rtt.begin(), rtt.end());
  double mean = 0;
  for (double r : rtt)
    mean += r;
  mean /= rtt.size();
  std::printf("one_way_median_us %.2f\none_way_mean_us %.2f\nround_trips %zu\n",
              rtt[rtt.size() / 2] / 2, mean / 2, rtt.size());
  return 0;
}
