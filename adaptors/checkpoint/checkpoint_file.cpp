#include "checkpoint/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace df::checkpoint {

namespace {

constexpr char kMagic[8] = {'D', 'F', 'C', 'K', 'P', 'T', '1', '\n'};

std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(data[k]);
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class Reader {
 public:
  Reader(const std::vector<char>& b, const std::string& file) : b_(b), file_(file) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(b_.data() + at_, n);
    at_ += n;
    return s;
  }
  std::vector<char> get_bytes(std::uint64_t n) {
    need(n);
    std::vector<char> out(b_.begin() + static_cast<std::ptrdiff_t>(at_),
                          b_.begin() + static_cast<std::ptrdiff_t>(at_ + n));
    at_ += n;
    return out;
  }
  bool done() const { return at_ == b_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > b_.size() - at_) throw CheckpointError(file_ + ": damaged (a record runs past the end of the payload)");
  }
  const std::vector<char>& b_;
  std::string file_;
  std::size_t at_ = 0;
};

void write_all(int fd, const char* data, std::size_t n, const std::string& file) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write " + file + ": " + std::strerror(errno));
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
}

}  // namespace

std::uint64_t CaseSource::fingerprint() const {
  std::uint64_t h = fnv1a(text.data(), text.size());
  for (const auto& o : overrides) {
    h = fnv1a("\n", 1, h);
    h = fnv1a(o.data(), o.size(), h);
  }
  return h;
}

std::string file_name(std::uint64_t step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "checkpoint_%09llu.dfc", static_cast<unsigned long long>(step));
  return buf;
}

// The payload is streamed: a small leading record, then each array's header and its
// bytes straight from the state, so a checkpoint costs no copy of the particle data
// beyond the state itself (the checksum is computed over the same pieces in order).
void write(const std::filesystem::path& file, const SolverState& s, const CaseSource& source) {
  Writer lead;
  lead.put(s.time);
  lead.put(s.steps);
  lead.put(s.verlet_counter);
  lead.put(s.removed);
  lead.put(s.released);
  lead.put_string(source.text);
  lead.put<std::uint64_t>(source.overrides.size());
  for (const auto& o : source.overrides) lead.put_string(o);
  lead.put<std::uint64_t>(s.arrays.size());
  std::vector<Writer> array_heads(s.arrays.size());
  std::uint64_t size = lead.bytes().size();
  std::uint64_t sum = fnv1a(lead.bytes().data(), lead.bytes().size());
  for (std::size_t k = 0; k < s.arrays.size(); ++k) {
    const RawArray& a = s.arrays[k];
    Writer& w = array_heads[k];
    w.put_string(a.name);
    w.put<std::uint64_t>(a.element_size);
    w.put<std::uint64_t>(a.count);
    sum = fnv1a(a.bytes.data(), a.bytes.size(), fnv1a(w.bytes().data(), w.bytes().size(), sum));
    size += w.bytes().size() + a.bytes.size();
  }
  Writer head;
  for (char c : kMagic) head.put(c);
  head.put(kFormatVersion);
  head.put<std::uint32_t>(static_cast<std::uint32_t>(s.dimension));
  head.put(source.fingerprint());
  head.put<std::uint64_t>(size);
  head.put(sum);

  const std::filesystem::path tmp = file.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + tmp.string() + ": " + std::strerror(errno));
  try {
    write_all(fd, head.bytes().data(), head.bytes().size(), tmp.string());
    write_all(fd, lead.bytes().data(), lead.bytes().size(), tmp.string());
    for (std::size_t k = 0; k < s.arrays.size(); ++k) {
      write_all(fd, array_heads[k].bytes().data(), array_heads[k].bytes().size(), tmp.string());
      write_all(fd, s.arrays[k].bytes.data(), s.arrays[k].bytes.size(), tmp.string());
    }
    if (::fsync(fd) != 0) throw std::runtime_error("cannot sync " + tmp.string() + ": " + std::strerror(errno));
  } catch (...) {
    ::close(fd);
    std::filesystem::remove(tmp);
    throw;
  }
  ::close(fd);
  std::filesystem::rename(tmp, file);
  // make the rename itself durable
  const int dir = ::open(file.parent_path().empty() ? "." : file.parent_path().c_str(), O_RDONLY);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

Checkpoint read(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(name + ": cannot be read");
  // the head, then the payload into one buffer (the file is never held twice)
  constexpr std::size_t kHead = 8 + 4 + 4 + 8 + 8 + 8;
  std::vector<char> head_bytes(kHead);
  in.read(head_bytes.data(), kHead);
  if (static_cast<std::size_t>(in.gcount()) < kHead || !std::equal(kMagic, kMagic + 8, head_bytes.begin()))
    throw CheckpointError(name + ": not a debrisflow checkpoint");
  Reader head(head_bytes, name);
  for (int k = 0; k < 8; ++k) head.get<char>();
  const auto version = head.get<std::uint32_t>();
  if (version != kFormatVersion)
    throw CheckpointError(name + ": format version " + std::to_string(version) + ", this debrisflow reads version " +
                          std::to_string(kFormatVersion));
  Checkpoint c;
  c.state.dimension = static_cast<int>(head.get<std::uint32_t>());
  const auto fingerprint = head.get<std::uint64_t>();
  const auto size = head.get<std::uint64_t>();
  const auto checksum = head.get<std::uint64_t>();
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(file, ec);
  const std::uint64_t stored = ec ? 0 : static_cast<std::uint64_t>(file_size) - kHead;
  if (stored != size)
    throw CheckpointError(name + ": truncated (" + std::to_string(stored) + " of " + std::to_string(size) +
                          " payload bytes)");
  std::vector<char> payload(size);
  in.read(payload.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uint64_t>(in.gcount()) != size) throw CheckpointError(name + ": cannot be read to its end");
  if (fnv1a(payload.data(), payload.size()) != checksum) throw CheckpointError(name + ": damaged (checksum mismatch)");
  Reader r(payload, name);
  c.state.time = r.get<Real>();
  c.state.steps = r.get<std::uint64_t>();
  c.state.verlet_counter = r.get<std::int64_t>();
  c.state.removed = r.get<std::uint64_t>();
  c.state.released = r.get<std::uint64_t>();
  c.source.text = r.get_string();
  const auto n_over = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n_over; ++k) c.source.overrides.push_back(r.get_string());
  const auto n_arrays = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n_arrays; ++k) {
    RawArray a;
    a.name = r.get_string();
    a.element_size = r.get<std::uint64_t>();
    a.count = r.get<std::uint64_t>();
    a.bytes = r.get_bytes(a.element_size * a.count);
    c.state.arrays.push_back(std::move(a));
  }
  if (!r.done()) throw CheckpointError(name + ": damaged (bytes after the last record)");
  if (c.source.fingerprint() != fingerprint) throw CheckpointError(name + ": damaged (case fingerprint mismatch)");
  return c;
}

std::vector<std::filesystem::path> list(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".dfc" && e.path().filename().string().rfind("checkpoint_", 0) == 0)
      out.push_back(e.path());
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.filename() > b.filename(); });
  return out;
}

}  // namespace df::checkpoint
