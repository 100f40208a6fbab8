#pragma once
// An MCAP writer (https://mcap.dev/spec, version 0): the container Foxglove and ROS 2 tools
// open directly. Chunked, uncompressed, with message indexes per chunk and a summary section
// (schemas, channels, statistics, chunk indexes, summary offsets), every CRC computed, so
// readers can seek by time and by channel. Pure: std only; payloads are opaque bytes (Taut's
// are XCDR1 with their encapsulation header, message encoding "cdr").

#include <cstdint>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace taut::recording {

class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// CRC-32 (ISO-HDLC, as zlib's crc32), continuing from `crc` (0 to start).
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

class McapWriter {
 public:
  struct Options {
    std::string profile;                // Header.profile ("" or e.g. "ros2")
    std::string library = "taut";       // Header.library
    std::size_t chunk_size = 1u << 20;  // a chunk is closed once its records reach this
  };

  // Creates (truncates) `path`; throws McapError naming it when it cannot.
  McapWriter(const std::string& path, Options options);
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;
  // Closes the file if close() was not called; errors are swallowed there (call close()).
  ~McapWriter();

  // A schema: name (e.g. "taut::msg::VehicleState"), encoding ("omgidl", "ros2idl",
  // "jsonschema", ...) and its text. Returns its id (from 1).
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  // A channel: topic, message encoding ("cdr", "json"), its schema (0: none), metadata.
  std::uint16_t add_channel(std::string_view topic, std::string_view message_encoding,
                            std::uint16_t schema_id,
                            const std::map<std::string, std::string>& metadata = {});
  // One message; times in nanoseconds (log_time: when recorded; publish_time: when sent).
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, const void* data, std::size_t size);

  // A Metadata record (name, key/value pairs), with its index in the summary.
  void add_metadata(std::string_view name, const std::map<std::string, std::string>& entries);

  // Writes the last chunk, the summary, the footer and the closing magic; throws McapError
  // naming the file on a write error. Idempotent.
  void close();

  std::uint64_t message_count() const { return message_count_; }

 private:
  struct ChunkIndexEntry {
    std::uint64_t start_ns, end_ns, chunk_offset, chunk_length, message_index_length;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t records_size;
  };
  void emit(std::string_view bytes);  // to the file, into the data section CRC
  void flush_chunk();
  // The summary section's Statistics record, and a Chunk Index record per chunk written.
  std::string statistics_record() const;
  std::vector<std::string> chunk_index_records() const;

  std::string path_;
  Options options_;
  std::ofstream out_;
  std::uint64_t offset_ = 0;  // bytes written so far
  std::uint32_t data_crc_ = 0;
  bool closed_ = false;

  std::vector<std::string> schema_records_, channel_records_, metadata_indexes_;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts_;
  std::uint64_t message_count_ = 0, first_ns_ = 0, last_ns_ = 0;

  // The open chunk: its records, its time span and, per channel, (log time, offset) pairs.
  std::string chunk_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::vector<ChunkIndexEntry> chunks_;
};

}  // namespace taut::recording
