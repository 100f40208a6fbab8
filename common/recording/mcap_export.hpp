#pragma once
// A run's recording as an MCAP file that Foxglove (and any MCAP reader) opens: one channel per
// topic, message encoding "cdr" with the bytes as received, schema encoding "omgidl" with the
// type's IDL; log and publish times are the reception time (Unix ns). Pure.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/recording/run_db.hpp"

namespace taut::recording {

struct McapExport {
  std::uint64_t messages = 0;
  std::map<std::string, std::uint64_t> per_topic;
};

// Channels derived from the records and written beside them (the bridge's scene): derive() is
// called with each record in order and appends (index into channels, payload) pairs, logged
// at the record's reception time.
struct McapDerived {
  struct Channel {
    std::string topic, message_encoding, schema_name, schema_encoding, schema;
  };
  std::vector<Channel> channels;
  std::function<void(const Record&, std::vector<std::pair<std::size_t, std::string>>&)> derive;
  // After the last record: what is still pending (logged at the last record's time).
  std::function<void(std::vector<std::pair<std::size_t, std::string>>&)> finish;
};

// Writes every record of `db` to `path` (truncated), and what `derived` makes of them; throws
// McapError or DbError naming the file, std::invalid_argument for a topic whose type has no IDL.
// The recording's meta is a Metadata record named "taut"; each (topic, writer) is a channel
// whose metadata names the writer, so a reader gets every record back as it was (mcap_reader).
McapExport export_mcap(const RecordingSource& db, const std::string& path,
                       const McapDerived* derived = nullptr);

}  // namespace taut::recording
