#pragma once
// A run's recording as an MCAP file that Foxglove (and any MCAP reader) opens: one channel per
// topic, message encoding "cdr" with the bytes as received, schema encoding "omgidl" with the
// type's IDL; log and publish times are the reception time (Unix ns). Pure.

#include <cstdint>
#include <map>
#include <string>

#include "common/recording/run_db.hpp"

namespace taut::recording {

struct McapExport {
  std::uint64_t messages = 0;
  std::map<std::string, std::uint64_t> per_topic;
};

// Writes every record of `db` to `path` (truncated); throws McapError or DbError naming the
// file, std::invalid_argument for a topic whose type has no IDL.
McapExport export_mcap(const RunDb& db, const std::string& path);

}  // namespace taut::recording
