#include "common/recording/mcap.hpp"

#include <algorithm>
#include <array>
#include <cstring>

namespace taut::recording {

namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

const std::array<std::uint32_t, 256>& crc_table() {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}

// Little-endian field writers into a byte string.
void u8(std::string& s, std::uint8_t v) { s.push_back(static_cast<char>(v)); }
template <class T>
void le(std::string& s, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    s.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFF));
  }
}
void str(std::string& s, std::string_view v) {
  le<std::uint32_t>(s, static_cast<std::uint32_t>(v.size()));
  s.append(v);
}
// A record: opcode, u64 length, content.
std::string record(std::uint8_t op, const std::string& content) {
  std::string r;
  u8(r, op);
  le<std::uint64_t>(r, content.size());
  r += content;
  return r;
}

}  // namespace

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  const auto& t = crc_table();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = t[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

McapWriter::McapWriter(const std::string& path, Options options)
    : path_(path), options_(std::move(options)), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw McapError(path + ": cannot create the MCAP file");
  emit(std::string_view(kMagic, sizeof kMagic));
  std::string header;
  str(header, options_.profile);
  str(header, options_.library);
  emit(record(kHeader, header));
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (const std::exception&) {
  }
}

void McapWriter::emit(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw McapError(path_ + ": write failed");
  data_crc_ = crc32(bytes.data(), bytes.size(), data_crc_);
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding,
                                     std::string_view data) {
  if (closed_) throw McapError(path_ + ": add_schema after close");
  if (schema_records_.size() >= 0xFFFE) throw McapError(path_ + ": too many schemas");
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  std::string content;
  le<std::uint16_t>(content, id);
  str(content, name);
  str(content, encoding);
  str(content, data);
  schema_records_.push_back(record(kSchema, content));
  emit(schema_records_.back());
  return id;
}

std::uint16_t McapWriter::add_channel(std::string_view topic, std::string_view message_encoding,
                                      std::uint16_t schema_id,
                                      const std::map<std::string, std::string>& metadata) {
  if (closed_) throw McapError(path_ + ": add_channel after close");
  if (schema_id > schema_records_.size()) {
    throw McapError(path_ + ": channel " + std::string(topic) + ": no schema " +
                    std::to_string(schema_id));
  }
  if (channel_records_.size() >= 0xFFFF) throw McapError(path_ + ": too many channels");
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  std::string content;
  le<std::uint16_t>(content, id);
  le<std::uint16_t>(content, schema_id);
  str(content, topic);
  str(content, message_encoding);
  std::string entries;
  for (const auto& [k, v] : metadata) {
    str(entries, k);
    str(entries, v);
  }
  str(content, entries);
  channel_records_.push_back(record(kChannel, content));
  emit(channel_records_.back());
  channel_message_counts_[id] = 0;
  return id;
}

void McapWriter::add_metadata(std::string_view name,
                              const std::map<std::string, std::string>& entries) {
  if (closed_) throw McapError(path_ + ": add_metadata after close");
  std::string content;
  str(content, name);
  std::string map;
  for (const auto& [k, v] : entries) {
    str(map, k);
    str(map, v);
  }
  str(content, map);
  const std::string r = record(kMetadata, content);
  std::string index;
  le<std::uint64_t>(index, offset_);
  le<std::uint64_t>(index, r.size());
  str(index, name);
  emit(r);
  metadata_indexes_.push_back(record(kMetadataIndex, index));
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const void* data, std::size_t size) {
  if (closed_) throw McapError(path_ + ": write after close");
  if (channel_id >= channel_records_.size()) {
    throw McapError(path_ + ": no channel " + std::to_string(channel_id));
  }
  if (chunk_.empty()) {
    chunk_start_ns_ = log_time_ns;
    chunk_end_ns_ = log_time_ns;
  }
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  std::string content;
  le<std::uint16_t>(content, channel_id);
  le<std::uint32_t>(content, sequence);
  le<std::uint64_t>(content, log_time_ns);
  le<std::uint64_t>(content, publish_time_ns);
  content.append(static_cast<const char*>(data), size);
  chunk_ += record(kMessage, content);

  if (message_count_ == 0) first_ns_ = last_ns_ = log_time_ns;
  first_ns_ = std::min(first_ns_, log_time_ns);
  last_ns_ = std::max(last_ns_, log_time_ns);
  ++message_count_;
  ++channel_message_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  ChunkIndexEntry e{};
  e.start_ns = chunk_start_ns_;
  e.end_ns = chunk_end_ns_;
  e.chunk_offset = offset_;
  e.records_size = chunk_.size();
  std::string content;
  le<std::uint64_t>(content, chunk_start_ns_);
  le<std::uint64_t>(content, chunk_end_ns_);
  le<std::uint64_t>(content, chunk_.size());
  le<std::uint32_t>(content, crc32(chunk_.data(), chunk_.size()));
  str(content, "");  // no compression
  le<std::uint64_t>(content, chunk_.size());
  content += chunk_;
  const std::string chunk = record(kChunk, content);
  e.chunk_length = chunk.size();
  emit(chunk);
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    e.message_index_offsets[channel] = offset_;
    std::string index;
    le<std::uint16_t>(index, channel);
    le<std::uint32_t>(index, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, at] : entries) {
      le<std::uint64_t>(index, t);
      le<std::uint64_t>(index, at);
    }
    emit(record(kMessageIndex, index));
  }
  e.message_index_length = offset_ - indexes_start;
  chunks_.push_back(std::move(e));
  chunk_.clear();
  chunk_index_.clear();
}

std::string McapWriter::statistics_record() const {
  std::string s;
  le<std::uint64_t>(s, message_count_);
  le<std::uint16_t>(s, static_cast<std::uint16_t>(schema_records_.size()));
  le<std::uint32_t>(s, static_cast<std::uint32_t>(channel_records_.size()));
  le<std::uint32_t>(s, 0);  // attachments
  le<std::uint32_t>(s, static_cast<std::uint32_t>(metadata_indexes_.size()));
  le<std::uint32_t>(s, static_cast<std::uint32_t>(chunks_.size()));
  le<std::uint64_t>(s, first_ns_);
  le<std::uint64_t>(s, last_ns_);
  std::string counts;
  for (const auto& [channel, n] : channel_message_counts_) {
    le<std::uint16_t>(counts, channel);
    le<std::uint64_t>(counts, n);
  }
  str(s, counts);
  return record(kStatistics, s);
}

std::vector<std::string> McapWriter::chunk_index_records() const {
  std::vector<std::string> indexes;
  for (const auto& c : chunks_) {
    std::string s;
    le<std::uint64_t>(s, c.start_ns);
    le<std::uint64_t>(s, c.end_ns);
    le<std::uint64_t>(s, c.chunk_offset);
    le<std::uint64_t>(s, c.chunk_length);
    std::string offsets;
    for (const auto& [channel, at] : c.message_index_offsets) {
      le<std::uint16_t>(offsets, channel);
      le<std::uint64_t>(offsets, at);
    }
    str(s, offsets);
    le<std::uint64_t>(s, c.message_index_length);
    str(s, "");
    le<std::uint64_t>(s, c.records_size);  // compressed size: as stored
    le<std::uint64_t>(s, c.records_size);
    indexes.push_back(record(kChunkIndex, s));
  }
  return indexes;
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  std::string end;
  le<std::uint32_t>(end, data_crc_);
  emit(record(kDataEnd, end));

  // The summary section, one group per record kind, and where each group starts.
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  struct Group {
    std::uint8_t op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto put = [&](const std::string& bytes) {
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    summary_crc = crc32(bytes.data(), bytes.size(), summary_crc);
    offset_ += bytes.size();
  };
  auto group = [&](std::uint8_t op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const auto& r : records) put(r);
    groups.push_back({op, start, offset_ - start});
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  group(kStatistics, {statistics_record()});
  group(kChunkIndex, chunk_index_records());
  group(kMetadataIndex, metadata_indexes_);

  const std::uint64_t offsets_start = offset_;
  for (const auto& g : groups) {
    std::string s;
    u8(s, g.op);
    le<std::uint64_t>(s, g.start);
    le<std::uint64_t>(s, g.length);
    put(record(kSummaryOffset, s));
  }
  // The footer: its CRC covers the summary, the offsets and the footer up to the CRC itself.
  std::string footer;
  u8(footer, kFooter);
  le<std::uint64_t>(footer, 8 + 8 + 4);
  le<std::uint64_t>(footer, summary_start);
  le<std::uint64_t>(footer, offsets_start);
  summary_crc = crc32(footer.data(), footer.size(), summary_crc);
  le<std::uint32_t>(footer, summary_crc);
  out_.write(footer.data(), static_cast<std::streamsize>(footer.size()));
  out_.write(kMagic, sizeof kMagic);
  out_.close();
  if (!out_) throw McapError(path_ + ": write failed");
}

}  // namespace taut::recording
