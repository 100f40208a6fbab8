#pragma once
// A run's recording: every sample seen on the DDS domain in one SQLite file (Debian's
// libsqlite3), with its topic, type, stamps, writer and CDR payload, plus key/value metadata
// (mission, warp, epoch). `taut run` writes it; `taut replay`, `taut export` and `taut plot`
// read it. Pure: no DDS (payloads are opaque bytes here).
//
// Schema (version 1):
//   meta(key TEXT PRIMARY KEY, value TEXT)
//   topics(id INTEGER PRIMARY KEY, name TEXT UNIQUE, type TEXT)
//   samples(id INTEGER PRIMARY KEY, topic_id INTEGER, reception_s REAL, stamp_s REAL,
//           source_stamp_s REAL, seq INTEGER, writer TEXT, cdr BLOB)

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace taut::recording {

class DbError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Record {
  std::string topic;
  std::string type;
  double reception_s = 0;         // [s, Unix wall] when our reader received it
  double stamp_s = 0;             // [s, sim] header.stamp_s
  double source_stamp_s = 0;      // [s, sim] header.source_stamp_s
  std::uint64_t seq = 0;          // header.seq
  std::string writer;             // writer GUID (text)
  std::vector<std::uint8_t> cdr;  // the serialized sample (CDR, with encapsulation header)
};

struct TopicCount {
  std::string topic, type;
  std::uint64_t samples = 0;
};

// What reads a recording back (taut plot, export, replay, the summaries): a RunDb, or an MCAP
// file (mcap_reader.hpp); open_recording() picks by the file's first bytes.
class RecordingSource {
 public:
  virtual ~RecordingSource() = default;
  virtual const std::string& path() const = 0;
  virtual std::string meta(const std::string& key, const std::string& fallback = "") const = 0;
  virtual std::map<std::string, std::string> all_meta() const = 0;
  virtual std::vector<TopicCount> topics() const = 0;
  // Every record of `topic` (empty: all topics) in recording order; stop early by returning
  // false. Records of `skip_payload_of` may come without their CDR bytes (large images).
  virtual void for_each(const std::string& topic, const std::function<bool(const Record&)>& f,
                        const std::string& skip_payload_of = "") const = 0;
};

class RunDb final : public RecordingSource {
 public:
  enum class Mode { kCreate, kRead };
  // kCreate: a new file (refuses an existing one); kRead: an existing Taut recording.
  // Throws DbError naming the file and what is wrong.
  RunDb(const std::string& path, Mode mode);
  ~RunDb();
  RunDb(const RunDb&) = delete;
  RunDb& operator=(const RunDb&) = delete;

  const std::string& path() const override { return path_; }

  // Writing: inserts are grouped into transactions; commit() ends the current one.
  void insert(const Record& r);
  void commit();
  void set_meta(const std::string& key, const std::string& value);

  // Reading.
  std::string meta(const std::string& key, const std::string& fallback = "") const override;
  std::map<std::string, std::string> all_meta() const override;
  std::vector<TopicCount> topics() const override;
  // Every record of `topic` (empty: all topics) in recording order; stop early by returning false.
  // Records of `skip_payload_of` come without their CDR bytes (large images: stamps only).
  void for_each(const std::string& topic, const std::function<bool(const Record&)>& f,
                const std::string& skip_payload_of = "") const override;

 private:
  void exec(const char* sql) const;
  int topic_id(const std::string& topic, const std::string& type);
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  bool in_transaction_ = false;
  std::map<std::string, int> topic_ids_;
};

}  // namespace taut::recording
