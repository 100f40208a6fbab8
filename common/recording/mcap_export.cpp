#include "common/recording/mcap_export.hpp"

#include <algorithm>
#include <cmath>

#include "common/recording/idl_schemas.hpp"
#include "common/recording/mcap.hpp"

namespace taut::recording {

McapExport export_mcap(const RecordingSource& db, const std::string& path,
                       const McapDerived* derived) {
  McapWriter w(path, {});
  std::map<std::string, std::uint16_t> schema_of_type;
  std::map<std::pair<std::string, std::string>, std::uint16_t> channel_of;  // (topic, writer)
  for (const auto& t : db.topics()) {
    if (!schema_of_type.count(t.type)) {
      schema_of_type[t.type] = w.add_schema(t.type, "omgidl", omgidl_schema(t.type));
    }
  }
  w.add_metadata("taut", db.all_meta());
  auto channel = [&](const Record& r) {
    const auto key = std::make_pair(r.topic, r.writer);
    auto it = channel_of.find(key);
    if (it == channel_of.end()) {
      std::map<std::string, std::string> meta;
      if (!r.writer.empty()) meta["writer"] = r.writer;
      it = channel_of.emplace(key, w.add_channel(r.topic, "cdr", schema_of_type.at(r.type), meta))
               .first;
    }
    return it->second;
  };
  std::vector<std::uint16_t> derived_channel;
  std::vector<std::uint32_t> derived_seq;
  if (derived) {
    for (const auto& c : derived->channels) {
      auto s = schema_of_type.find(c.schema_name);
      if (s == schema_of_type.end()) {
        s = schema_of_type
                .emplace(c.schema_name, w.add_schema(c.schema_name, c.schema_encoding, c.schema))
                .first;
      }
      derived_channel.push_back(w.add_channel(c.topic, c.message_encoding, s->second));
      derived_seq.push_back(0);
    }
  }
  McapExport out;
  std::vector<std::pair<std::size_t, std::string>> extra;
  std::uint64_t last_ns = 0;
  // The derived messages in `extra`, logged at `ns`.
  auto write_extra = [&](std::uint64_t ns) {
    for (const auto& [index, payload] : extra) {
      w.write(derived_channel.at(index), ++derived_seq.at(index), ns, ns, payload.data(),
              payload.size());
      ++out.messages;
      ++out.per_topic[derived->channels[index].topic];
    }
  };
  db.for_each("", [&](const Record& r) {
    const auto ns = static_cast<std::uint64_t>(std::llround(std::max(0.0, r.reception_s) * 1e9));
    w.write(channel(r), static_cast<std::uint32_t>(r.seq), ns, ns, r.cdr.data(), r.cdr.size());
    ++out.messages;
    ++out.per_topic[r.topic];
    if (derived && derived->derive) {
      extra.clear();
      derived->derive(r, extra);
      write_extra(ns);
    }
    last_ns = ns;
    return true;
  });
  if (derived && derived->finish) {
    extra.clear();
    derived->finish(extra);
    write_extra(last_ns);
  }
  w.close();
  return out;
}

}  // namespace taut::recording
