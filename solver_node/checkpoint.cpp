#include "solver_node/checkpoint.hpp"

#include "node/safe_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <vector>

namespace solver {

namespace {
constexpr char kMagic[8] = {'S', 'P', 'H', 'C', 'K', 'P', 'T', '1'};
constexpr uint32_t kVersion = 3, kOldestRead = 2, kByteOrder = 0x01020304;

uint64_t fnv1a(const char* p, size_t n) {
  uint64_t h = 1469598103934665603ULL;
  for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ULL;
  return h;
}

template <class T> void put(std::string& b, const T& v) { b.append(reinterpret_cast<const char*>(&v), sizeof v); }

struct Reader {
  const std::string& b;
  const std::string& path;
  size_t pos = 0;
  void need(size_t n) const {
    if (n > b.size() - pos) throw CheckpointError(path + ": truncated checkpoint");
  }
  template <class T> T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b.data() + pos, sizeof v);
    pos += sizeof v;
    return v;
  }
  void array(Eigen::ArrayXd& a, int32_t n) {
    need(static_cast<size_t>(n) * sizeof(double));
    a.resize(n);
    std::memcpy(a.data(), b.data() + pos, static_cast<size_t>(n) * sizeof(double));
    pos += static_cast<size_t>(n) * sizeof(double);
  }
};

std::string errno_text() { return std::strerror(errno); }
}  // namespace

std::string checkpoint_file(const std::string& dir) { return dir + "/checkpoint.bin"; }

void prepare_checkpoint_dir(const std::string& dir) {
  struct stat st;
  if (stat(dir.c_str(), &st) != 0) {
    if (errno != ENOENT || mkdir(dir.c_str(), 0777) != 0)
      throw std::invalid_argument("--checkpoint-dir " + dir + ": cannot create the folder: " + errno_text());
  } else if (!S_ISDIR(st.st_mode)) {
    throw std::invalid_argument("--checkpoint-dir " + dir + ": exists and is not a folder");
  }
  const std::string probe = dir + "/.checkpoint-probe";
  const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::invalid_argument("--checkpoint-dir " + dir + ": cannot write there: " + errno_text());
  close(fd);
  unlink(probe.c_str());
}

void write_checkpoint(const std::string& dir, const Checkpoint& c) {
  const sph::RestartState& st = c.state;
  const int32_t n = static_cast<int32_t>(st.x.size());
  const int32_t k = st.visc_ax.size() == n && st.visc_ay.size() == n ? n : 0;
  std::string b;
  b.reserve(120 + c.config_yaml.size() + (6 * static_cast<size_t>(n) + 2 * static_cast<size_t>(k)) * sizeof(double));
  b.append(kMagic, sizeof kMagic);
  put(b, kVersion);
  put(b, kByteOrder);
  put(b, c.run_id);
  put(b, c.start_utime);
  put(b, static_cast<int64_t>(st.step));
  put(b, st.t);
  put(b, st.last_dt);
  put(b, st.max_acceleration);
  put(b, st.skin);
  put(b, n);
  put(b, c.fluid);
  put(b, static_cast<uint64_t>(c.config_yaml.size()));
  b += c.config_yaml;
  auto append = [&](const Eigen::ArrayXd& a) {
    b.append(reinterpret_cast<const char*>(a.data()), a.size() * sizeof(double));
  };
  for (const Eigen::ArrayXd* a : {&st.x, &st.y, &st.u, &st.v, &st.rho, &st.m}) {
    if (a->size() != n) throw CheckpointError("checkpoint arrays differ in size");
    append(*a);
  }
  put(b, k);
  if (k > 0) {
    append(st.visc_ax);
    append(st.visc_ay);
  }
  put(b, fnv1a(b.data(), b.size()));

  try {
    node::write_file_atomically(checkpoint_file(dir), b);
  } catch (const std::runtime_error& e) {
    throw CheckpointError(e.what());
  }
}

Checkpoint read_checkpoint(const std::string& dir) {
  const std::string path = checkpoint_file(dir);
  struct stat st;
  if (stat(path.c_str(), &st) != 0) throw CheckpointError(path + ": no checkpoint: " + errno_text());
  if (!S_ISREG(st.st_mode)) throw CheckpointError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open");
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() < sizeof kMagic + 8 || std::memcmp(b.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(path + ": not a solver_node checkpoint (bad magic)");
  uint64_t sum;
  std::memcpy(&sum, b.data() + b.size() - sizeof sum, sizeof sum);
  if (b.size() < sizeof kMagic + 8 + sizeof sum || fnv1a(b.data(), b.size() - sizeof sum) != sum)
    throw CheckpointError(path + ": checksum mismatch (truncated or corrupt)");
  Reader r{b, path, sizeof kMagic};
  const uint32_t version = r.get<uint32_t>();
  if (version < kOldestRead || version > kVersion)
    throw CheckpointError(path + ": unsupported checkpoint version " + std::to_string(version));
  if (r.get<uint32_t>() != kByteOrder) throw CheckpointError(path + ": written on a machine of other byte order");
  Checkpoint c;
  sph::RestartState& s = c.state;
  c.run_id = r.get<int64_t>();
  c.start_utime = r.get<int64_t>();
  s.step = r.get<int64_t>();
  s.t = r.get<double>();
  s.last_dt = r.get<double>();
  s.max_acceleration = r.get<double>();
  if (version >= 3) s.skin = r.get<double>();
  const int32_t n = r.get<int32_t>();
  c.fluid = r.get<int32_t>();
  if (n < 0 || c.fluid < 0 || c.fluid > n) throw CheckpointError(path + ": bad particle counts");
  const uint64_t len = r.get<uint64_t>();
  r.need(len);
  c.config_yaml = b.substr(r.pos, len);
  r.pos += len;
  for (Eigen::ArrayXd* a : {&s.x, &s.y, &s.u, &s.v, &s.rho, &s.m}) r.array(*a, n);
  if (version >= 3) {
    const int32_t k = r.get<int32_t>();
    if (k != 0 && k != n) throw CheckpointError(path + ": bad viscous acceleration count");
    r.array(s.visc_ax, k);
    r.array(s.visc_ay, k);
  }
  if (r.pos + sizeof sum != b.size()) throw CheckpointError(path + ": trailing bytes");
  return c;
}

}  // namespace solver
