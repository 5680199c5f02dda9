// The suite's heartbeats: every node of the loop publishes its /diagnostics status at 4 Hz
// (SuiteNode's health timer) with its pid and host. nav_error_monitor listens to them to name a
// node that stops beating -- roscpp alone cannot: it keeps counting a dead publisher's link until
// the TCP connection times out, so the consumers still say "1 publisher connected". Whether the
// silent node's process is gone, stopped (SIGSTOP) or running without answering is read from
// /proc when it runs on this host, from the master's registration (lookupNode) otherwise.
// Header-only: used by the monitor alone.
#pragma once

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/master.h>
#include <ros/ros.h>

namespace fai {
namespace ros_io {

class Heartbeats {
 public:
  enum class Process { kGone, kStopped, kRunning, kUnknown };
  struct Silent {
    std::string node;
    double seconds = 0.0;  // since its last heartbeat
    Process process = Process::kUnknown;
    std::string text;  // "gyro_platform stopped answering (no heartbeat for 3.1 s; ...)"
  };

  static std::string thisHost() {
    char h[256] = {0};
    ::gethostname(h, sizeof(h) - 1);
    return h;
  }

  // Whether the master's port still accepts a connection (within 1 s). A plain TCP connect,
  // not ros::master::check(): that is an XML-RPC call, unusable once the node is shutting down
  // (when roslaunch, seeing its master die, stops the nodes).
  static bool masterReachable() {
    addrinfo hints{}, *res = nullptr;
    hints.ai_socktype = SOCK_STREAM;
    const std::string port = std::to_string(ros::master::getPort());
    if (::getaddrinfo(ros::master::getHost().c_str(), port.c_str(), &hints, &res) != 0 || !res)
      return false;
    bool ok = false;
    for (addrinfo* a = res; a && !ok; a = a->ai_next) {
      const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK, a->ai_protocol);
      if (fd < 0)
        continue;
      if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
        ok = true;
      } else if (errno == EINPROGRESS) {
        pollfd p{fd, POLLOUT, 0};
        int err = 0;
        socklen_t len = sizeof(err);
        ok = ::poll(&p, 1, 1000) == 1 && ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) == 0 &&
             err == 0;
      }
      ::close(fd);
    }
    ::freeaddrinfo(res);
    return ok;
  }

  // Listens for the statuses of `nodes` ("free_azimuth_ins: <node>", hardware_id <node>).
  void start(ros::NodeHandle& nh, const std::vector<std::string>& nodes, std::recursive_mutex* m) {
    nodes_.insert(nodes.begin(), nodes.end());
    host_ = thisHost();
    sub_ = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [this, m](const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
          const std::lock_guard<std::recursive_mutex> lock(*m);
          for (const auto& s : a->status) {
            if (!nodes_.count(s.hardware_id) || s.name != "free_azimuth_ins: " + s.hardware_id)
              continue;
            Beat& b = beats_[s.hardware_id];
            b.last = ros::WallTime::now();
            for (const auto& kv : s.values) {
              if (kv.key == "pid")
                b.pid = std::atol(kv.value.c_str());
              else if (kv.key == "host")
                b.host = kv.value;
            }
          }
        });
  }

  // The nodes heard from once whose last heartbeat is older than `timeout` s.
  std::vector<Silent> silent(double timeout) const {
    std::vector<Silent> out;
    const ros::WallTime now = ros::WallTime::now();
    for (const auto& kv : beats_) {
      const double dt = (now - kv.second.last).toSec();
      if (dt <= timeout)
        continue;
      Silent s;
      s.node = kv.first;
      s.seconds = dt;
      std::string how;
      s.process = process(kv.first, kv.second, &how);
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.1f", dt);
      s.text = kv.first + " stopped answering (no heartbeat for " + buf + " s; " + how + ")";
      out.push_back(s);
    }
    return out;
  }
  // Seconds since `node`'s last heartbeat (0 if never heard from).
  double silentFor(const std::string& node) const {
    const auto it = beats_.find(node);
    return it == beats_.end() ? 0.0 : (ros::WallTime::now() - it->second.last).toSec();
  }

 private:
  struct Beat {
    ros::WallTime last;
    long pid = 0;
    std::string host;
  };

  Process process(const std::string& node, const Beat& b, std::string* how) const {
    if (b.pid > 0 && b.host == host_) {
      std::ifstream f("/proc/" + std::to_string(b.pid) + "/stat");
      std::string line;
      if (!f || !std::getline(f, line)) {
        *how = "its process is gone";
        return Process::kGone;
      }
      // pid (comm) state ...: comm may hold spaces, the state follows the last ')'.
      const auto p = line.rfind(')');
      const char st = p != std::string::npos && p + 2 < line.size() ? line[p + 2] : '?';
      const std::string pid = std::to_string(b.pid);
      if (st == 'Z' || st == 'X') {
        *how = "its process is gone (" + pid + " exited)";
        return Process::kGone;
      }
      if (st == 'T' || st == 't') {
        *how = "its process " + pid + " is stopped (SIGSTOP or a debugger): frozen";
        return Process::kStopped;
      }
      *how = "its process " + pid + " still runs but does not answer: frozen or overloaded";
      return Process::kRunning;
    }
    // Another host: the master still lists a node that was killed outright, not one that left.
    XmlRpc::XmlRpcValue args, result, payload;
    args[0] = ros::this_node::getName();
    args[1] = ros::names::append(ros::this_node::getNamespace(), node);
    if (!ros::master::execute("lookupNode", args, result, payload, false)) {
      *how = "it has left the ROS graph";
      return Process::kGone;
    }
    *how = "it is still registered on " + (b.host.empty() ? std::string("its host") : b.host);
    return Process::kUnknown;
  }

  std::set<std::string> nodes_;
  std::map<std::string, Beat> beats_;
  std::string host_;
  ros::Subscriber sub_;
};

}  // namespace ros_io
}  // namespace fai
