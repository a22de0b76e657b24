#include "logger_node/logger_node.hpp"

#include "node/safe_decode.hpp"
#include "sph/config.hpp"

#include "logger_node/run_directory.hpp"
#include "node/shutdown.hpp"

#include <sphlcm/heartbeat_t.hpp>
#include <sphlcm/run_info_t.hpp>

#include <cerrno>
#include <ctime>
#include <regex>

namespace logger {

namespace {
using sphlcm::heartbeat_t;

constexpr const char* kSolverNodeName = "solver_node";
// Messages LCM may queue per subscription while a write stalls (default 30
// drops silently); ~75 MB of 74 KB state chunks at most.
constexpr int kQueueCapacity = 1000;
// How long a stop request still drains what is already queued, in the
// logger's own CPU time: on a busy machine a descheduled logger would
// otherwise spend the budget waiting and drop what had already arrived.
constexpr double kDrainCpuSeconds = 0.25;

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Every payload goes through the one checked decode (node/safe_decode.hpp):
// the generated decode crashes on hostile string lengths.
template <class Msg> bool decode(Msg& msg, const lcm::ReceiveBuffer* rbuf) { return node::safe_decode(*rbuf, msg); }

// The logger only counts what it lost: no fields kept, any run on the bus.
node::AssemblerLimits counting_only() {
  node::AssemblerLimits l;
  l.keep_fields = false;
  return l;
}

std::chrono::duration<double> seconds(double s) { return std::chrono::duration<double>(s); }
}  // namespace

std::string default_channel_regex(const node::NodeRuntime& runtime) {
  std::string regex;
  for (const char* base : {node::channel::kState, node::channel::kDiagnostics, node::channel::kRunInfo,
                           node::channel::kHeartbeat, node::channel::kMonitor,
                           node::channel::kLatticeFlow})
    regex += (regex.empty() ? "(" : "|") + runtime.channel(base);
  return regex + ")";
}

LoggerNode::LoggerNode(LoggerOptions options)
    : options_(std::move(options)),
      runtime_("logger_node", options_.node),
      regex_(options_.channels.empty() ? default_channel_regex(runtime_) : options_.channels),
      state_channel_(runtime_.channel(node::channel::kState)),
      pending_(options_.buffer_bytes),
      snapshots_(counting_only()) {
  // LCM 1.3.1's C++ subscribe does not check for a failed (bad-regex)
  // subscription, so check first; std::regex is close enough to GLib's PCRE.
  try {
    std::regex check(regex_);
  } catch (const std::regex_error& e) {
    throw LogError(node::kExitBadInput, "bad --channels regex '" + regex_ + "': " + e.what());
  }
  manifest_.start_utime = node::now_utime();
  if (!options_.run_dir.empty()) open_log(options_.run_dir);
  subscribe();  // last: nothing may throw once handlers point at this
  last_flush_ = last_manifest_ = Clock::now();
  runtime_.set_state(heartbeat_t::READY, status_text());
}

LoggerNode::~LoggerNode() {
  try {
    finish();
  } catch (...) {  // already reported by fail()
  }
  for (lcm::Subscription* s : subscriptions_) runtime_.lcm().unsubscribe(s);
}

void LoggerNode::subscribe() {
  auto add = [this](const std::string& channel, auto handler) {
    lcm::Subscription* s = runtime_.lcm().subscribe(channel, handler, this);
    s->setQueueCapacity(kQueueCapacity);
    subscriptions_.push_back(s);
  };
  // Recording and run tracking are separate: the run info and the solver's
  // heartbeat matter even when --channels does not record them.
  add(regex_, &LoggerNode::on_message);
  add(runtime_.channel(node::channel::kRunInfo), &LoggerNode::on_run_info);
  add(runtime_.channel(node::channel::kHeartbeat), &LoggerNode::on_heartbeat);
}

std::filesystem::path LoggerNode::log_path() const {
  return run_dir_.empty() ? std::filesystem::path() : run_dir_ / kLogFileName;
}

template <class F> void LoggerNode::guarded(F&& body) {
  if (error_) return;  // after a failure nothing more is recorded
  try {
    body();
  } catch (const LogError& e) {
    error_ = e;
  } catch (const std::exception& e) {
    error_ = LogError(node::kExitError, std::string("recording failed: ") + e.what());
  } catch (...) {
    error_ = LogError(node::kExitError, "recording failed: unknown error");
  }
}

template <class F> void LoggerNode::failing_on_error(F&& body) {
  try {
    body();
  } catch (const LogError& e) {
    fail(e);
    throw;
  }
}

void LoggerNode::on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  guarded([&] {
    bool stored = true;
    if (writer_) write(channel, rbuf->data, rbuf->data_size, rbuf->recv_utime);
    else stored = pending_.push(channel, rbuf->data, rbuf->data_size, rbuf->recv_utime);
    if (stored && channel == state_channel_) track_state(*rbuf);
  });
}

void LoggerNode::on_run_info(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  guarded([&] {
    sphlcm::run_info_t info;
    if (!decode(info, rbuf)) {
      ++manifest_.undecodable;
      return;
    }
    if (have_run_info_) return;  // the first plausible run info names the run
    // Only a run a solver could make names the run: a forged one announcing
    // 2e9 particles or a config no solver would accept is just a bad message.
    try {
      node::check_announced_particles(info.particles, 4, false);
      (void)sph::Config::from_text(info.config_yaml, "run_info");
    } catch (const std::exception&) {
      ++manifest_.undecodable;
      return;
    }
    have_run_info_ = true;
    manifest_.run_id = info.run_id;
    manifest_.case_name = info.case_name;
    manifest_.formulation = info.pressure_gradient;
    manifest_.config_yaml = info.config_yaml;
    manifest_.version = info.version;
    runtime_.set_run_id(info.run_id);
    if (!writer_) {
      const int64_t when = info.start_utime > 0 ? info.start_utime : node::now_utime();
      open_log(create_run_dir(options_.runs_root, info.case_name, info.pressure_gradient, when));
    }
    update_manifest();
  });
}

void LoggerNode::on_heartbeat(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  guarded([&] {
    heartbeat_t hb;
    if (!decode(hb, rbuf)) {
      ++manifest_.undecodable;
      return;
    }
    if (hb.node != kSolverNodeName || !have_run_info_ || hb.run_id != manifest_.run_id) return;
    if ((hb.state == heartbeat_t::DONE || hb.state == heartbeat_t::ERROR) && solver_end_state_ < 0) {
      solver_end_state_ = hb.state;
      solver_end_time_ = Clock::now();
    }
  });
}

void LoggerNode::track_state(const lcm::ReceiveBuffer& rbuf) {
  if (!node::safe_decode(rbuf, chunk_) || snapshots_.add(chunk_) == node::SnapshotAssembler::Result::Invalid)
    ++manifest_.undecodable;
}

void LoggerNode::open_log(const std::filesystem::path& dir) {
  ensure_dir(dir);
  const std::filesystem::path path = dir / kLogFileName;
  claim_new_file(path);
  writer_ = std::make_unique<EventLogWriter>(path.string());
  run_dir_ = dir;
  for (const PendingEvent& e : pending_.take()) write(e.channel, e.data.data(), e.data.size(), e.utime);
  update_manifest();
}

void LoggerNode::write(const std::string& channel, const void* data, size_t size, int64_t utime) {
  writer_->write(channel, data, size, utime);
  ChannelCount& count = manifest_.channels[channel];
  ++count.messages;
  count.bytes += static_cast<int64_t>(size);
  manifest_.events = writer_->events();
  if (!recording_) {
    recording_ = true;
    runtime_.set_state(heartbeat_t::RUNNING, status_text());
  }
}

int LoggerNode::handle(int timeout_ms) {
  errno = 0;
  const int rc = runtime_.lcm().handleTimeout(timeout_ms);
  const int err = errno;
  failing_on_error([&] {
    if (error_) throw *error_;
    if (rc < 0 && err != EINTR) throw LogError(node::kExitError, "LCM failed on " + runtime_.url());
  });
  return rc > 0 ? rc : 0;  // a signal (EINTR) just means: check the stop flag
}

bool LoggerNode::spin_once(int timeout_ms) {
  handle(timeout_ms);
  failing_on_error([&] {
    const auto now = Clock::now();
    if (writer_ && now - last_flush_ >= seconds(options_.flush_period)) {
      writer_->flush();
      last_flush_ = now;
    }
    if (writer_ && now - last_manifest_ >= seconds(options_.manifest_period)) update_manifest();
  });
  runtime_.set_text(status_text());
  runtime_.tick();
  return !node::stop_requested() && !solver_finished_for_good();
}

bool LoggerNode::solver_finished_for_good() const {
  return options_.exit_when_done && solver_end_state_ >= 0 &&
         Clock::now() - solver_end_time_ >= seconds(options_.done_linger);
}

void LoggerNode::run() {
  while (spin_once(100)) {
  }
  if (node::stop_requested()) {  // keep what already arrived
    const double until = thread_cpu_seconds() + kDrainCpuSeconds;
    while (thread_cpu_seconds() < until && handle(0) > 0) {
    }
  }
  finish();
}

void LoggerNode::update_manifest() {
  if (run_dir_.empty()) return;
  if (writer_) writer_->flush();  // never claim more than the file holds
  manifest_.end_utime = node::now_utime();
  manifest_.buffer_overflow = pending_.dropped();
  manifest_.state_chunks_missing = snapshots_.missing_chunks();
  manifest_.snapshots_complete = snapshots_.complete();
  manifest_.snapshots_incomplete = snapshots_.incomplete();
  write_manifest(manifest_, run_dir_ / kManifestFileName);
  last_manifest_ = Clock::now();
}

void LoggerNode::finish() {
  if (finished_) return;
  finished_ = true;
  failing_on_error([&] {
    snapshots_.abandon_pending();
    if (!writer_ && !pending_.empty())  // no run info ever came: keep the data anyway
      open_log(create_run_dir(options_.runs_root, "unknown", "unknown", node::now_utime()));
    manifest_.status = solver_end_state_ == heartbeat_t::DONE ? "complete" : "ended_early";
    if (writer_) writer_->close();
    update_manifest();
  });
  runtime_.set_state(heartbeat_t::DONE, status_text());
}

void LoggerNode::fail(const LogError& error) {
  error_ = error;
  finished_ = true;
  manifest_.status = "ended_early";
  manifest_.error = error.what();
  try {  // as far as the disk still lets us
    if (writer_) writer_->close();
  } catch (const LogError&) {
  }
  try {
    update_manifest();
  } catch (const LogError&) {
  }
  runtime_.set_state(heartbeat_t::ERROR, error.what());
}

std::string LoggerNode::status_text() const {
  const int64_t dropped = pending_.dropped() + snapshots_.missing_chunks();
  return "events " + std::to_string(manifest_.events) + ", dropped " + std::to_string(dropped) +
         ", undecodable " + std::to_string(manifest_.undecodable) + ", " +
         (run_dir_.empty() ? std::string("buffering") : log_path().string());
}

}  // namespace logger
