// The MCAP writer against the specification (mcap.dev/spec, version 0), read back by an
// independent little reader here: record framing, the CRCs (chunks, data section, summary),
// message indexes that point at their messages, chunk indexes and statistics that add up.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "common/recording/idl_schemas.hpp"
#include "common/recording/mcap.hpp"
#include "common/recording/mcap_export.hpp"
#include "common/recording/mcap_reader.hpp"
#include "common/recording/run_db.hpp"

namespace taut::recording {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A cursor over little-endian fields.
struct Cursor {
  const std::string& b;
  std::size_t at;
  template <class T>
  T le() {
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      v |= static_cast<T>(static_cast<T>(static_cast<unsigned char>(b.at(at + i))) << (8 * i));
    }
    at += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = le<std::uint32_t>();
    std::string s = b.substr(at, n);
    at += n;
    return s;
  }
};

struct Rec {
  std::uint8_t op;
  std::size_t start, content, end;  // offsets: the opcode, the content, one past the record
};
Rec record_at(const std::string& b, std::size_t at) {
  Cursor c{b, at + 1};
  const auto len = c.le<std::uint64_t>();
  return {static_cast<std::uint8_t>(b.at(at)), at, at + 9, at + 9 + static_cast<std::size_t>(len)};
}

const std::string kMagic("\x89MCAP0\r\n", 8);

class Mcap : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (fs::temp_directory_path() /
             ("taut-mcap-" + std::to_string(::getpid()) + "-" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".mcap"))
                .string();
  }
  void TearDown() override { fs::remove(path_); }
  std::string path_;
};

TEST(Crc32, MatchesTheCheckValue) {
  // The CRC-32/ISO-HDLC check value, and continuing a CRC over two parts.
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32("6789", 4, crc32("12345", 5)), 0xCBF43926u);
}

TEST_F(Mcap, AWrittenFileReadsBackWholeWithEveryCrcAndIndex) {
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::string>>> sent;
  {
    McapWriter w(path_, {"", "taut-test", 4096});  // small chunks: many of them
    const auto s1 = w.add_schema("taut::msg::A", "omgidl", "struct A { long x; };");
    const auto s2 = w.add_schema("B", "jsonschema", "{}");
    const auto a = w.add_channel("taut/a", "cdr", s1, {{"k", "v"}});
    const auto b = w.add_channel("taut/b", "json", s2);
    const auto c = w.add_channel("taut/c", "cdr", 0);
    for (std::uint32_t i = 0; i < 500; ++i) {
      const std::uint16_t ch = i % 7 == 0 ? c : (i % 2 ? a : b);
      const std::string payload(10 + i % 50, static_cast<char>('a' + i % 26));
      const std::uint64_t t = 1'000'000'000ull + 1'000'000ull * i;
      w.write(ch, i, t, t - 5, payload.data(), payload.size());
      sent[ch].emplace_back(t, payload);
    }
    EXPECT_EQ(w.message_count(), 500u);
    w.close();
  }
  const std::string f = slurp(path_);
  ASSERT_GE(f.size(), 2 * kMagic.size());
  EXPECT_EQ(f.substr(0, 8), kMagic);
  EXPECT_EQ(f.substr(f.size() - 8), kMagic);

  // The footer: summary offsets, and the summary CRC over summary, offsets and footer head.
  const std::size_t footer = f.size() - 8 - (1 + 8 + 20);
  ASSERT_EQ(static_cast<unsigned char>(f[footer]), 0x02);
  Cursor fc{f, footer + 9};
  const auto summary_start = fc.le<std::uint64_t>();
  const auto offsets_start = fc.le<std::uint64_t>();
  const auto summary_crc = fc.le<std::uint32_t>();
  ASSERT_GT(summary_start, 0u);
  ASSERT_GT(offsets_start, summary_start);
  EXPECT_EQ(crc32(f.data() + summary_start, footer + 1 + 8 + 16 - summary_start), summary_crc);

  // The data section: header, schemas, channels, chunks with their message indexes, data end.
  std::size_t at = 8;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::string>>> got;
  std::map<std::uint16_t, std::string> topics;
  int chunks = 0;
  bool data_end = false;
  while (at < summary_start) {
    const Rec r = record_at(f, at);
    ASSERT_LE(r.end, summary_start) << "record at " << at;
    Cursor c{f, r.content};
    if (r.op == 0x01) {
      EXPECT_EQ(c.str(), "");
      EXPECT_EQ(c.str(), "taut-test");
    } else if (r.op == 0x04) {
      const auto id = c.le<std::uint16_t>();
      c.le<std::uint16_t>();
      topics[id] = c.str();
    } else if (r.op == 0x06) {
      ++chunks;
      const auto start = c.le<std::uint64_t>(), end = c.le<std::uint64_t>();
      const auto size = c.le<std::uint64_t>();
      const auto crc = c.le<std::uint32_t>();
      EXPECT_EQ(c.str(), "");
      ASSERT_EQ(c.le<std::uint64_t>(), size);
      EXPECT_EQ(crc32(f.data() + c.at, size), crc) << "chunk at " << at;
      const std::size_t records = c.at;
      std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> offsets;
      for (std::size_t m = records; m < records + size;) {
        const Rec mr = record_at(f, m);
        ASSERT_EQ(mr.op, 0x05);
        Cursor mc{f, mr.content};
        const auto ch = mc.le<std::uint16_t>();
        mc.le<std::uint32_t>();
        const auto t = mc.le<std::uint64_t>();
        EXPECT_EQ(mc.le<std::uint64_t>(), t - 5);
        EXPECT_GE(t, start);
        EXPECT_LE(t, end);
        got[ch].emplace_back(t, f.substr(mc.at, mr.end - mc.at));
        offsets[ch].emplace_back(t, m - records);
        m = mr.end;
      }
      // The message indexes after the chunk: one per channel in it, pointing at each message.
      std::size_t i = r.end;
      for (std::size_t n = 0; n < offsets.size(); ++n) {
        const Rec ir = record_at(f, i);
        ASSERT_EQ(ir.op, 0x07);
        Cursor ic{f, ir.content};
        const auto ch = ic.le<std::uint16_t>();
        const auto bytes = ic.le<std::uint32_t>();
        ASSERT_EQ(bytes, offsets[ch].size() * 16);
        for (const auto& [t, off] : offsets[ch]) {
          EXPECT_EQ(ic.le<std::uint64_t>(), t);
          EXPECT_EQ(ic.le<std::uint64_t>(), off);
        }
        i = ir.end;
      }
      at = i;
      continue;
    } else if (r.op == 0x0F) {
      EXPECT_EQ(c.le<std::uint32_t>(), crc32(f.data(), r.start)) << "data section CRC";
      data_end = true;
    }
    at = r.end;
  }
  EXPECT_TRUE(data_end);
  EXPECT_GT(chunks, 5);
  EXPECT_EQ(got, sent);
  EXPECT_EQ(topics,
            (std::map<std::uint16_t, std::string>{{0, "taut/a"}, {1, "taut/b"}, {2, "taut/c"}}));

  // The summary: schemas, channels, statistics and chunk indexes, each group where the summary
  // offsets say it is.
  std::map<std::uint8_t, int> kinds;
  for (std::size_t s = summary_start; s < offsets_start;) {
    const Rec r = record_at(f, s);
    ++kinds[r.op];
    Cursor c{f, r.content};
    if (r.op == 0x0B) {
      EXPECT_EQ(c.le<std::uint64_t>(), 500u);
      EXPECT_EQ(c.le<std::uint16_t>(), 2u);
      EXPECT_EQ(c.le<std::uint32_t>(), 3u);
      c.le<std::uint32_t>();
      c.le<std::uint32_t>();
      EXPECT_EQ(c.le<std::uint32_t>(), static_cast<std::uint32_t>(chunks));
      EXPECT_EQ(c.le<std::uint64_t>(), 1'000'000'000u);
      EXPECT_EQ(c.le<std::uint64_t>(), 1'000'000'000u + 499'000'000u);
    } else if (r.op == 0x08) {
      c.le<std::uint64_t>();
      c.le<std::uint64_t>();
      const auto chunk_at = c.le<std::uint64_t>();
      const auto chunk_length = c.le<std::uint64_t>();
      const Rec chunk = record_at(f, chunk_at);
      EXPECT_EQ(chunk.op, 0x06);
      EXPECT_EQ(chunk.end - chunk.start, chunk_length);
    }
    s = r.end;
  }
  EXPECT_EQ(kinds[0x03], 2);
  EXPECT_EQ(kinds[0x04], 3);
  EXPECT_EQ(kinds[0x0B], 1);
  EXPECT_EQ(kinds[0x08], chunks);
  int groups = 0;
  for (std::size_t s = offsets_start; s < footer;) {
    const Rec r = record_at(f, s);
    ASSERT_EQ(r.op, 0x0E);
    Cursor c{f, r.content};
    const auto op = static_cast<std::uint8_t>(f[c.at]);
    c.at += 1;
    const auto start = c.le<std::uint64_t>();
    EXPECT_EQ(record_at(f, start).op, op);
    ++groups;
    s = r.end;
  }
  EXPECT_EQ(groups, 4);
}

TEST_F(Mcap, BadUseIsRefusedNamingTheFile) {
  McapWriter w(path_, {});
  EXPECT_THROW(w.add_channel("t", "cdr", 3), McapError);
  EXPECT_THROW(w.write(0, 0, 0, 0, "x", 1), McapError);
  w.close();
  EXPECT_THROW(w.add_schema("a", "omgidl", ""), McapError);
  try {
    McapWriter bad("/nonexistent-dir/x.mcap", {});
    ADD_FAILURE() << "created";
  } catch (const McapError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent-dir/x.mcap: cannot create the MCAP file");
  }
}

TEST(IdlSchemas, ATypesSchemaIsItsIdlWithCommonInPlaceOfTheInclude) {
  const std::string s = omgidl_schema("taut::msg::VehicleState");
  EXPECT_EQ(s.find("#include"), std::string::npos) << s;
  EXPECT_NE(s.find("struct SampleHeader"), std::string::npos);
  EXPECT_LT(s.find("struct SampleHeader"), s.find("struct VehicleState"));
  EXPECT_EQ(s.find("struct Health"), std::string::npos) << "another file's type came along";
  EXPECT_NE(omgidl_schema("taut::msg::Health").find("struct TopicHealth"), std::string::npos);
  EXPECT_THROW(omgidl_schema("taut::msg::Vehicle"), std::invalid_argument);
}

// A recording exported to MCAP: one channel per topic with its type's IDL, every record as a
// message, the statistics of the summary counting them.
TEST_F(Mcap, ARecordingExportsEveryRecordWithItsSchema) {
  const std::string db_file = path_ + ".sqlite";
  fs::remove(db_file);
  {
    RunDb db(db_file, RunDb::Mode::kCreate);
    for (int i = 0; i < 30; ++i) {
      Record r;
      r.topic = i % 3 ? "taut/vehicle_state" : "taut/health";
      r.type = i % 3 ? "taut::msg::VehicleState" : "taut::msg::Health";
      r.reception_s = 1.8e9 + 0.05 * i;
      r.seq = static_cast<std::uint64_t>(i);
      r.cdr = {0, 1, 0, 0, static_cast<std::uint8_t>(i)};
      db.insert(r);
    }
    db.commit();
  }
  const RunDb db(db_file, RunDb::Mode::kRead);
  const McapExport e = export_mcap(db, path_);
  fs::remove(db_file);
  EXPECT_EQ(e.messages, 30u);
  EXPECT_EQ(e.per_topic.at("taut/vehicle_state"), 20u);
  EXPECT_EQ(e.per_topic.at("taut/health"), 10u);

  const std::string f = slurp(path_);
  const std::size_t footer = f.size() - 8 - (1 + 8 + 20);
  Cursor fc{f, footer + 9};
  const auto summary_start = fc.le<std::uint64_t>();
  std::map<std::string, std::string> schemas;  // name -> encoding
  std::set<std::string> topics;
  std::uint64_t counted = 0;
  for (std::size_t s = summary_start; s < footer;) {
    const Rec r = record_at(f, s);
    Cursor c{f, r.content};
    if (r.op == 0x03) {
      c.le<std::uint16_t>();
      const std::string name = c.str();
      const std::string encoding = c.str();
      EXPECT_EQ(c.str(), omgidl_schema(name));
      schemas[name] = encoding;
    } else if (r.op == 0x04) {
      c.le<std::uint16_t>();
      EXPECT_GT(c.le<std::uint16_t>(), 0u) << "a channel without its schema";
      topics.insert(c.str());
      EXPECT_EQ(c.str(), "cdr");
    } else if (r.op == 0x0B) {
      counted = c.le<std::uint64_t>();
    }
    s = r.end;
  }
  EXPECT_EQ(schemas, (std::map<std::string, std::string>{{"taut::msg::Health", "omgidl"},
                                                         {"taut::msg::VehicleState", "omgidl"}}));
  EXPECT_EQ(topics, (std::set<std::string>{"taut/health", "taut/vehicle_state"}));
  EXPECT_EQ(counted, 30u);
}

}  // namespace
}  // namespace taut::recording

namespace taut::recording {
namespace {
// Derived channels (the bridge's scene) are written beside the records, counted per topic.
TEST(McapDerivedChannels, AreWrittenBesideTheRecords) {
  const std::string base =
      (std::filesystem::temp_directory_path() / ("taut-mcap-derived-" + std::to_string(::getpid())))
          .string();
  std::filesystem::remove(base + ".sqlite");
  {
    RunDb db(base + ".sqlite", RunDb::Mode::kCreate);
    for (int i = 0; i < 10; ++i) {
      Record r;
      r.topic = "taut/vehicle_state";
      r.type = "taut::msg::VehicleState";
      r.reception_s = 1.8e9 + i;
      r.cdr = {0, 1, 0, 0};
      db.insert(r);
    }
    db.commit();
  }
  McapDerived d;
  d.channels = {{"/even", "json", "x.Even", "jsonschema", "{}"}};
  int seen = 0;
  d.derive = [&](const Record&, std::vector<std::pair<std::size_t, std::string>>& out) {
    if (seen++ % 2 == 0) out.emplace_back(0, "{\"n\":" + std::to_string(seen) + "}");
  };
  const RunDb db(base + ".sqlite", RunDb::Mode::kRead);
  const McapExport e = export_mcap(db, base + ".mcap", &d);
  EXPECT_EQ(seen, 10);
  EXPECT_EQ(e.messages, 15u);
  EXPECT_EQ(e.per_topic.at("/even"), 5u);
  EXPECT_EQ(e.per_topic.at("taut/vehicle_state"), 10u);
  std::filesystem::remove(base + ".sqlite");
  std::filesystem::remove(base + ".mcap");
}
}  // namespace
}  // namespace taut::recording

namespace taut::recording {
namespace {

// A payload that starts with a SampleHeader (little-endian CDR): seq, stamp, source stamp.
std::vector<std::uint8_t> header_cdr(std::uint64_t seq, double stamp, double source) {
  std::vector<std::uint8_t> b = {0, 1, 0, 0};
  auto put = [&](auto v) {
    std::uint8_t raw[8];
    std::memcpy(raw, &v, 8);
    b.insert(b.end(), raw, raw + 8);
  };
  put(seq);
  put(stamp);
  put(source);
  put(stamp);
  b.push_back(0x5a);  // the rest of a sample
  return b;
}

class McapRead : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = (std::filesystem::temp_directory_path() /
             ("taut-mcap-read-" + std::to_string(::getpid()) + "-" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name()))
                .string();
    std::filesystem::remove(base_ + ".sqlite");
    RunDb db(base_ + ".sqlite", RunDb::Mode::kCreate);
    db.set_meta("mission_file", "/m/fig6a.yaml");
    db.set_meta("warp", "4");
    for (int i = 0; i < 3000; ++i) {
      Record r;
      r.topic = i % 3 ? "taut/vehicle_state" : "taut/health";
      r.type = i % 3 ? "taut::msg::VehicleState" : "taut::msg::Health";
      r.writer = i % 2 ? "w-odd" : "w-even";
      r.reception_s = 1.8e9 + 0.01 * i;
      r.seq = static_cast<std::uint64_t>(i + 1);
      r.stamp_s = 0.04 * i;
      r.source_stamp_s = 0.04 * i - 0.5;
      r.cdr = header_cdr(r.seq, r.stamp_s, r.source_stamp_s);
      r.cdr.resize(r.cdr.size() + 800, static_cast<std::uint8_t>(i));  // several chunks
      db.insert(r);
      records_.push_back(r);
    }
    db.commit();
  }
  void TearDown() override {
    std::filesystem::remove(base_ + ".sqlite");
    std::filesystem::remove(base_ + ".mcap");
    std::filesystem::remove(base_ + ".cut.mcap");
  }
  std::string base_;
  std::vector<Record> records_;
};

// An exported recording reads back record for record: topic, type, writer, reception time,
// the header's stamps and sequence, the bytes; and its meta.
TEST_F(McapRead, AnExportReadsBackAsTheRecording) {
  {
    const RunDb db(base_ + ".sqlite", RunDb::Mode::kRead);
    export_mcap(db, base_ + ".mcap");
  }
  const auto source = open_recording(base_ + ".mcap");
  const auto* reader = dynamic_cast<const McapReader*>(source.get());
  ASSERT_NE(reader, nullptr) << "picked by its magic bytes";
  EXPECT_EQ(source->meta("mission_file"), "/m/fig6a.yaml");
  EXPECT_EQ(source->meta("warp"), "4");
  EXPECT_EQ(source->meta("nothing", "fallback"), "fallback");
  std::map<std::string, std::uint64_t> counts;
  for (const auto& t : source->topics()) counts[t.topic] = t.samples;
  EXPECT_EQ(counts["taut/vehicle_state"], 2000u);
  EXPECT_EQ(counts["taut/health"], 1000u);
  std::size_t i = 0;
  source->for_each("", [&](const Record& r) {
    const Record& want = records_.at(i++);
    EXPECT_EQ(r.topic, want.topic);
    EXPECT_EQ(r.type, want.type);
    EXPECT_EQ(r.writer, want.writer);
    EXPECT_EQ(r.seq, want.seq);
    EXPECT_DOUBLE_EQ(r.stamp_s, want.stamp_s);
    EXPECT_DOUBLE_EQ(r.source_stamp_s, want.source_stamp_s);
    EXPECT_NEAR(r.reception_s, want.reception_s, 1e-6);
    EXPECT_EQ(r.cdr, want.cdr);
    return !HasFailure();
  });
  EXPECT_EQ(i, records_.size());
  std::size_t health = 0;
  source->for_each(
      "taut/health",
      [&](const Record& r) {
        ++health;
        EXPECT_TRUE(r.cdr.empty()) << "skip_payload_of";
        return true;
      },
      "taut/health");
  EXPECT_EQ(health, 1000u);
  if (reader) {
    EXPECT_FALSE(reader->truncated());
  }
  // And the SQLite file is still opened as such.
  EXPECT_NE(dynamic_cast<RunDb*>(open_recording(base_ + ".sqlite").get()), nullptr);
}

// A file cut off mid-chunk (a writer that died) reads up to its last complete chunk.
TEST_F(McapRead, ACutFileReadsToItsLastCompleteRecord) {
  {
    const RunDb db(base_ + ".sqlite", RunDb::Mode::kRead);
    export_mcap(db, base_ + ".mcap");
  }
  const std::string whole = slurp(base_ + ".mcap");
  std::ofstream(base_ + ".cut.mcap", std::ios::binary) << whole.substr(0, whole.size() / 2);
  const McapReader cut(base_ + ".cut.mcap");
  std::size_t n = 0;
  cut.for_each("", [&](const Record& r) {
    EXPECT_EQ(r.cdr, records_.at(n).cdr);
    ++n;
    return true;
  });
  EXPECT_TRUE(cut.truncated());
  EXPECT_GT(n, 500u);
  EXPECT_LT(n, records_.size());
  // Not MCAP: named.
  std::ofstream(base_ + ".cut.mcap", std::ios::binary) << "SQLite format 3";
  try {
    McapReader bad(base_ + ".cut.mcap");
    FAIL() << "no error";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find(base_ + ".cut.mcap: not an MCAP file"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace taut::recording
