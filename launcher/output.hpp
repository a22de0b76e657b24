// Node output, line by line: "[name] line" on the launcher's stdout and the
// plain line in the node's log file, both written as soon as a line is whole.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace launcher {

// Where the lines of one source (a node, or the launcher itself) go.
class LineWriter {
 public:
  // `terminal_fd` < 0: log only. Opens (appends to) `log_path` unless empty.
  LineWriter(std::string prefix, int terminal_fd, const std::string& log_path);
  ~LineWriter();
  LineWriter(const LineWriter&) = delete;
  LineWriter& operator=(const LineWriter&) = delete;

  void line(std::string_view text);
  void flush();

 private:
  std::string prefix_;
  int terminal_fd_;
  std::FILE* log_ = nullptr;
};

// Splits a byte stream into lines; a partial line waits for its end, unless
// it grows past a limit or the stream ends.
class LineBuffer {
 public:
  void feed(std::string_view bytes, LineWriter& out);
  void finish(LineWriter& out);

 private:
  std::string pending_;
};

// Writes all of `text` to `fd`, retrying on EINTR; a closed reader is ignored.
void write_all(int fd, std::string_view text);

}  // namespace launcher
