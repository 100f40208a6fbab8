#include "common/recording/mcap_reader.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "common/cdr/cdr_header.hpp"
#include "common/recording/mcap.hpp"

namespace taut::recording {

namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// Little-endian fields of a record's content; ok() turns false on reading past its end.
class Fields {
 public:
  explicit Fields(std::string_view s) : s_(s) {}
  template <class T>
  T le() {
    T v = 0;
    if (at_ + sizeof(T) > s_.size()) {
      bad_ = true;
      return v;
    }
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      v = static_cast<T>(
          v | static_cast<T>(static_cast<std::uint64_t>(static_cast<unsigned char>(s_[at_ + i]))
                             << (8 * i)));
    }
    at_ += sizeof(T);
    return v;
  }
  std::string_view bytes(std::size_t n) {
    if (at_ + n > s_.size() || at_ + n < at_) {
      bad_ = true;
      return {};
    }
    const auto out = s_.substr(at_, n);
    at_ += n;
    return out;
  }
  std::string_view str() { return bytes(le<std::uint32_t>()); }
  std::string_view rest() { return bytes(s_.size() - at_); }
  std::map<std::string, std::string> map() {
    Fields m(str());
    std::map<std::string, std::string> out;
    while (m.ok() && !m.done()) {
      const std::string k(m.str());
      out[k] = std::string(m.str());
    }
    bad_ = bad_ || !m.ok();
    return out;
  }
  bool ok() const { return !bad_; }
  bool done() const { return at_ >= s_.size(); }

 private:
  std::string_view s_;
  std::size_t at_ = 0;
  bool bad_ = false;
};

// A Channel record after its id: topic, the schema's type name, the Taut writer.
McapReader::ChannelInfo channel_of(Fields& f, const std::map<std::uint16_t, std::string>& schemas) {
  const auto schema = f.le<std::uint16_t>();
  McapReader::ChannelInfo c;
  c.topic = std::string(f.str());
  f.str();  // message encoding
  const auto meta = f.map();
  if (const auto w = meta.find("writer"); w != meta.end()) c.writer = w->second;
  const auto s = schemas.find(schema);
  c.type = s == schemas.end() ? std::string() : s->second;
  return c;
}

// A Chunk record's records, read in place; nullopt if cut off. Throws McapError, naming
// `path`, for a compressed chunk.
std::optional<std::string_view> chunk_records(Fields& f, const std::string& path) {
  f.le<std::uint64_t>();
  f.le<std::uint64_t>();
  f.le<std::uint64_t>();  // uncompressed size
  f.le<std::uint32_t>();  // CRC
  const std::string compression(f.str());
  const auto size = f.le<std::uint64_t>();
  const auto inner = f.bytes(size);
  if (!f.ok()) return std::nullopt;
  if (!compression.empty()) {
    throw McapError(path + ": a chunk compressed with " + compression +
                    ": only uncompressed chunks are read (re-export it uncompressed)");
  }
  return inner;
}

}  // namespace

McapReader::McapReader(const std::string& path) : path_(path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw McapError(path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw McapError(path + ": not a regular file");
  }
  size_ = static_cast<std::size_t>(st.st_size);
  if (size_ < sizeof kMagic) {
    ::close(fd);
    throw McapError(path + ": not an MCAP file (shorter than its magic bytes)");
  }
  void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (m == MAP_FAILED) throw McapError(path + ": cannot map: " + std::strerror(errno));
  data_ = static_cast<const char*>(m);
  if (std::memcmp(data_, kMagic, sizeof kMagic) != 0) {
    ::munmap(const_cast<char*>(data_), size_);
    throw McapError(path + ": not an MCAP file (no magic bytes)");
  }
  // One pass for the channels, the meta and the counts per topic.
  scan([&](std::uint16_t channel, std::uint32_t, std::uint64_t, std::string_view) {
    const auto it = channels_.find(channel);
    if (it == channels_.end()) return true;
    auto& c = counts_[it->second.topic];
    c.topic = it->second.topic;
    c.type = it->second.type;
    ++c.samples;
    return true;
  });
}

McapReader::~McapReader() {
  if (data_) ::munmap(const_cast<char*>(data_), size_);
}

template <class F>
void McapReader::scan(F&& on_message) const {
  const std::string_view file(data_, size_);
  // Records from `at` to `end`; a chunk's records are read in place (uncompressed only).
  auto records = [&](auto& self, std::string_view region, bool top) -> bool {
    std::size_t at = 0;
    while (at < region.size()) {
      if (region.size() - at < 9) {
        truncated_ = true;
        return false;
      }
      Fields head(region.substr(at, 9));
      const auto op = head.le<std::uint8_t>();
      const auto length = head.le<std::uint64_t>();
      if (length > region.size() - at - 9) {
        truncated_ = true;  // cut off mid-record: what came before stands
        return false;
      }
      Fields f(region.substr(at + 9, length));
      at += 9 + length;
      switch (op) {
        case 0x03: {  // Schema
          const auto id = f.le<std::uint16_t>();
          schemas_[id] = std::string(f.str());
          break;
        }
        case 0x04: {  // Channel
          const auto id = f.le<std::uint16_t>();
          auto c = channel_of(f, schemas_);
          if (f.ok()) channels_[id] = std::move(c);
          break;
        }
        case 0x05: {  // Message
          const auto channel = f.le<std::uint16_t>();
          const auto sequence = f.le<std::uint32_t>();
          const auto log_time = f.le<std::uint64_t>();
          f.le<std::uint64_t>();  // publish time
          const auto data = f.rest();
          if (f.ok() && !on_message(channel, sequence, log_time, data)) return false;
          break;
        }
        case 0x06: {  // Chunk
          const auto inner = chunk_records(f, path_);
          if (!inner) {
            truncated_ = true;
            return false;
          }
          if (!self(self, *inner, false)) return false;
          break;
        }
        case 0x0C: {  // Metadata
          const std::string name(f.str());
          const auto entries = f.map();
          if (f.ok() && name == "taut") {
            for (const auto& [k, v] : entries) meta_[k] = v;
          }
          break;
        }
        case 0x0F:  // Data End: the summary follows, nothing we need is in it
          if (top) return false;
          break;
        default:
          break;  // Header, indexes, attachments, statistics: not needed to read it back
      }
    }
    return true;
  };
  records(records, file.substr(sizeof kMagic), true);
}

std::string McapReader::meta(const std::string& key, const std::string& fallback) const {
  const auto it = meta_.find(key);
  return it == meta_.end() ? fallback : it->second;
}

std::vector<TopicCount> McapReader::topics() const {
  std::vector<TopicCount> out;
  for (const auto& [name, c] : counts_) out.push_back(c);
  return out;
}

void McapReader::for_each(const std::string& topic, const std::function<bool(const Record&)>& f,
                          const std::string& skip_payload_of) const {
  Record r;
  scan([&](std::uint16_t channel, std::uint32_t sequence, std::uint64_t log_time,
           std::string_view data) {
    const auto it = channels_.find(channel);
    if (it == channels_.end() || (!topic.empty() && it->second.topic != topic)) return true;
    r.topic = it->second.topic;
    r.type = it->second.type;
    r.writer = it->second.writer;
    r.reception_s = static_cast<double>(log_time) * 1e-9;
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(data.data());
    const auto h = cdr::cdr_header(std::span<const std::uint8_t>(bytes, data.size()));
    r.seq = h ? h->seq : sequence;
    r.stamp_s = h ? h->stamp_s : 0;
    r.source_stamp_s = h ? h->source_stamp_s : 0;
    if (r.topic == skip_payload_of) {
      r.cdr.clear();
    } else {
      r.cdr.assign(bytes, bytes + data.size());
    }
    return f(r);
  });
}

std::unique_ptr<RecordingSource> open_recording(const std::string& path) {
  char head[sizeof kMagic] = {};
  {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      const auto n = ::read(fd, head, sizeof head);
      ::close(fd);
      if (n == static_cast<ssize_t>(sizeof head) && std::memcmp(head, kMagic, sizeof kMagic) == 0) {
        return std::make_unique<McapReader>(path);
      }
    }
  }
  return std::make_unique<RunDb>(path, RunDb::Mode::kRead);
}

std::string recording_in(const std::string& run) {
  struct stat st {};
  if (::stat(run.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return run;
  const std::string sqlite = run + "/recording.sqlite", mcap = run + "/recording.mcap";
  if (::stat(sqlite.c_str(), &st) != 0 && ::stat(mcap.c_str(), &st) == 0) return mcap;
  return sqlite;
}

}  // namespace taut::recording
