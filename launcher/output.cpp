#include "launcher/output.hpp"

#include <cerrno>
#include <unistd.h>

namespace launcher {

namespace {
// A node that prints without newlines (a progress bar) still shows up.
constexpr size_t kMaxPartialLine = 64 * 1024;
}

void write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // EPIPE and friends: the terminal is gone; keep supervising
    text.remove_prefix(static_cast<size_t>(n));
  }
}

LineWriter::LineWriter(std::string prefix, int terminal_fd, const std::string& log_path)
    : prefix_(std::move(prefix)), terminal_fd_(terminal_fd) {
  if (!log_path.empty()) log_ = std::fopen(log_path.c_str(), "ae");  // e: close-on-exec
}

LineWriter::~LineWriter() {
  if (log_) std::fclose(log_);
}

void LineWriter::line(std::string_view text) {
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  if (terminal_fd_ >= 0) {
    std::string out;
    out.reserve(prefix_.size() + text.size() + 1);
    out.append(prefix_).append(text).push_back('\n');
    write_all(terminal_fd_, out);  // one write per line keeps nodes' lines apart
  }
  if (log_) {
    std::fwrite(text.data(), 1, text.size(), log_);
    std::fputc('\n', log_);
  }
}

void LineWriter::flush() {
  if (log_) std::fflush(log_);
}

void LineBuffer::feed(std::string_view bytes, LineWriter& out) {
  pending_.append(bytes);
  size_t start = 0;
  for (size_t nl; (nl = pending_.find('\n', start)) != std::string::npos; start = nl + 1)
    out.line(std::string_view(pending_).substr(start, nl - start));
  pending_.erase(0, start);
  if (pending_.size() > kMaxPartialLine) {
    out.line(pending_);
    pending_.clear();
  }
}

void LineBuffer::finish(LineWriter& out) {
  if (!pending_.empty()) out.line(pending_);
  pending_.clear();
}

}  // namespace launcher
