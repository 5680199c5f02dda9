// The lockstep between the nodes of the scheme. Each topic carries one message per loop step
// (or per output sample), in order: a StepQueue checks the sequence numbers (a gap is a lost
// message, a repeat or an older step is time going backwards) and holds messages until the
// node has every input of a step. Results do not depend on arrival order or timing, only on
// the step numbers, so a run is deterministic however the nodes are scheduled.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include <ros/callback_queue_interface.h>
#include <ros/publisher.h>

namespace fai {
namespace ros_io {

// Steps a topic carries: every step 0..last, or every `stride`-th plus the last.
struct StepSequence {
  int64_t stride = 1;
  int64_t last = 0;
  int64_t first = 0;
  int64_t after(int64_t s) const { return s + stride < last ? s + stride : (s < last ? last : -1); }
  bool contains(int64_t s) const {
    return s >= first && s <= last && ((s - first) % stride == 0 || s == last);
  }
};

template <class T>
class StepQueue {
 public:
  enum class Result { kOk, kOld, kGap, kBeyond };
  StepQueue(std::string topic, StepSequence seq)
      : topic_(std::move(topic)), seq_(seq), next_(seq.first) {}

  // Checks the step number against the sequence; stores the value when it is the next one.
  Result push(int64_t step, T&& value, std::string* why) {
    if (next_ < 0 || step > seq_.last) {
      *why = "step " + std::to_string(step) + " on " + topic_ + " is beyond the last step " +
             std::to_string(seq_.last);
      return Result::kBeyond;
    }
    if (step < next_) {
      *why = "step " + std::to_string(step) + " on " + topic_ + " after step " +
             std::to_string(next_ - 1) + ": a repeated step, or time going backwards";
      return Result::kOld;
    }
    if (step != next_) {
      *why = "message gap on " + topic_ + ": expected step " + std::to_string(next_) +
             ", got step " + std::to_string(step) + " (a message was lost)";
      return Result::kGap;
    }
    q_.emplace_back(step, std::move(value));
    next_ = seq_.after(step);
    return Result::kOk;
  }
  bool has(int64_t step) const { return !q_.empty() && q_.front().first == step; }
  const T& front() const { return q_.front().second; }
  void pop() { q_.pop_front(); }
  bool empty() const { return q_.empty(); }
  size_t size() const { return q_.size(); }
  int64_t nextExpected() const { return next_; }
  const std::string& topic() const { return topic_; }

 private:
  std::string topic_;
  StepSequence seq_;
  int64_t next_;
  std::deque<std::pair<int64_t, T>> q_;
};

// The loop's data callbacks without roscpp's queue hand-off (about 0.8 us a delivery):
//  - separate processes: ImmediateCallbackQueue runs each callback at once in roscpp's network
//    thread, which delivers the message (that thread is the only one running them);
//  - the composed process: ChainedCallbackQueue collects the callbacks a publish call triggers
//    and runs them right after that call returns, in the publishing thread. Running them inside
//    the call would nest publishes under roscpp's publication locks and can deadlock against
//    its network thread when a new connection arrives.
// Each node's process() is guarded against re-entry. Results depend only on step numbers.
class ImmediateCallbackQueue : public ros::CallbackQueueInterface {
 public:
  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t /*owner_id*/) override {
    callback->call();
  }
  void removeByID(uint64_t /*owner_id*/) override {}
};

class ChainedCallbackQueue : public ros::CallbackQueueInterface {
 public:
  ChainedCallbackQueue();
  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id) override;
  void removeByID(uint64_t /*owner_id*/) override {}
  // Runs the collected callbacks (and those they cause), unless already running them.
  void drain();
  // The process's chain, if the composed suite set one up.
  static ChainedCallbackQueue* instance();
  static void install(ChainedCallbackQueue* q);

 private:
  std::mutex mutex_;
  std::deque<ros::CallbackInterfacePtr> pending_;
  bool draining_ = false;
  std::thread::id owner_;
};

// Holds messages until the topic has at least `min_subscribers`, so that nothing published
// while the graph is still connecting is lost; then publishes in order.
template <class M>
class GatedPublisher {
 public:
  GatedPublisher() = default;
  GatedPublisher(ros::Publisher pub, int min_subscribers)
      : pub_(std::move(pub)), min_(min_subscribers) {}
  void publish(const boost::shared_ptr<M>& m) {
    if (!open_) {
      held_.push_back(m);
      flush();
      return;
    }
    pub_.publish(m);
    if (ChainedCallbackQueue* chain = ChainedCallbackQueue::instance())
      chain->drain();
  }
  // Publishes what is held once enough subscribers are connected; true when open.
  bool flush() {
    if (!open_ && static_cast<int>(pub_.getNumSubscribers()) >= min_) {
      open_ = true;
      std::deque<boost::shared_ptr<M>> held;
      held.swap(held_);
      for (const auto& m : held)
        publish(m);  // with the chain's callbacks run after each
    }
    return open_;
  }
  bool open() const { return open_; }
  size_t held() const { return held_.size(); }
  std::string topic() const { return pub_.getTopic(); }
  int minSubscribers() const { return min_; }
  uint32_t subscribers() const { return pub_.getNumSubscribers(); }

 private:
  ros::Publisher pub_;
  int min_ = 0;
  bool open_ = false;
  std::deque<boost::shared_ptr<M>> held_;
};

// Re-entry guard for a node's process().
class Busy {
 public:
  explicit Busy(bool* flag) : flag_(flag), entered_(!*flag) { *flag_ = true; }
  ~Busy() {
    if (entered_)
      *flag_ = false;
  }
  bool entered() const { return entered_; }

 private:
  bool* flag_;
  bool entered_;
};

}  // namespace ros_io
}  // namespace fai
