// Fixture for in-process logger tests: one memq:// LCM shared by the logger
// and whatever publishes (memq delivers only within one instance).
#pragma once

#include "fake_solver.hpp"
#include "logger_node/logger_node.hpp"
#include "node/shutdown.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <memory>

class LoggerTest : public ::testing::Test {
 protected:
  void SetUp() override { node::clear_stop(); }
  void TearDown() override { node::clear_stop(); }

  logger::LoggerOptions options() const {
    logger::LoggerOptions o;
    o.node.shared_lcm = lcm_;
    o.runs_root = (tmp_ / "runs").string();
    o.done_linger = 0.05;  // memq has everything queued already
    return o;
  }
  // Records what is queued, then stops as on SIGINT.
  static void drain(logger::LoggerNode& logger) {
    node::request_stop();
    logger.run();
  }

  std::shared_ptr<lcm::LCM> lcm_ = std::make_shared<lcm::LCM>("memq://");
  TempDir tmp_;
  FakeSolver solver_{*lcm_};
};
