#include "common/recording/mcap_export.hpp"

#include <algorithm>
#include <cmath>

#include "common/recording/idl_schemas.hpp"
#include "common/recording/mcap.hpp"

namespace taut::recording {

McapExport export_mcap(const RunDb& db, const std::string& path) {
  McapWriter w(path, {});
  std::map<std::string, std::uint16_t> schema_of_type, channel_of_topic;
  for (const auto& t : db.topics()) {
    auto s = schema_of_type.find(t.type);
    if (s == schema_of_type.end()) {
      s = schema_of_type.emplace(t.type, w.add_schema(t.type, "omgidl", omgidl_schema(t.type)))
              .first;
    }
    channel_of_topic[t.topic] = w.add_channel(t.topic, "cdr", s->second);
  }
  McapExport out;
  db.for_each("", [&](const Record& r) {
    const auto ns = static_cast<std::uint64_t>(std::llround(std::max(0.0, r.reception_s) * 1e9));
    w.write(channel_of_topic.at(r.topic), static_cast<std::uint32_t>(r.seq), ns, ns, r.cdr.data(),
            r.cdr.size());
    ++out.messages;
    ++out.per_topic[r.topic];
    return true;
  });
  w.close();
  return out;
}

}  // namespace taut::recording
