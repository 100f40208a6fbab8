#pragma once
// Reads an MCAP file back as a recording (the same interface as a RunDb's reading side), so
// `taut plot`, `taut export` and `taut replay` take a run's MCAP as they take its SQLite file.
// It reads what Taut writes and any MCAP of Taut's types: the data section record by record,
// uncompressed chunks (a compressed one is refused, naming its compression), Metadata records
// named "taut" as the recording's meta, a channel's "writer" metadata as the writer. A file cut
// off mid-record (a writer that crashed) reads to its last complete record (truncated()).
// Each record's stamps come from its CDR header; a payload without one keeps 0. Pure: std only.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/recording/run_db.hpp"

namespace taut::recording {

class McapReader final : public RecordingSource {
 public:
  // Reads the file's index of channels and meta; throws McapError naming the file when it is
  // not MCAP or is damaged before its first message.
  explicit McapReader(const std::string& path);
  ~McapReader() override;
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::string& path() const override { return path_; }
  std::string meta(const std::string& key, const std::string& fallback = "") const override;
  std::map<std::string, std::string> all_meta() const override { return meta_; }
  std::vector<TopicCount> topics() const override;
  void for_each(const std::string& topic, const std::function<bool(const Record&)>& f,
                const std::string& skip_payload_of = "") const override;

  bool truncated() const { return truncated_; }

  // What a Channel record says: its topic, its schema's type name, the Taut writer.
  struct ChannelInfo {
    std::string topic, type, writer;
  };

 private:
  // Calls on_message(channel, sequence, log_time, data, size) for every message in file order,
  // and collects schemas, channels and metadata; stops when it returns false.
  template <class F>
  void scan(F&& on_message) const;

  std::string path_;
  const char* data_ = nullptr;  // the file, mapped read-only
  std::size_t size_ = 0;
  mutable std::map<std::uint16_t, std::string> schemas_;
  mutable std::map<std::uint16_t, ChannelInfo> channels_;
  mutable std::map<std::string, std::string> meta_;
  mutable bool truncated_ = false;
  std::map<std::string, TopicCount> counts_;
};

// The recording at `path`: MCAP (by its magic bytes) or a Taut SQLite recording.
std::unique_ptr<RecordingSource> open_recording(const std::string& path);
// A run's recording: `run` itself when it is a file, else run/recording.sqlite, else
// run/recording.mcap when only that exists.
std::string recording_in(const std::string& run);

}  // namespace taut::recording
