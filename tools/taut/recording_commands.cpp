// taut export RUN --topic T [--csv|--json]   and   taut replay RUN
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "common/dds/cdr.hpp"
#include "common/dds/msg_codec.hpp"
#include "common/dds/topics.hpp"
#include "common/dds/writer.hpp"
#include "common/recording/mcap_export.hpp"
#include "common/recording/mcap_reader.hpp"
#include "common/recording/run_db.hpp"
#include "tool_support.hpp"
#include "tools/bridge/scene_stream.hpp"

namespace taut::cli {

namespace {

std::string db_path(const std::string& run) { return recording::recording_in(run); }

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// One CSV row per sample: every scalar field as its own column ("nav.x_m"), every sequence
// as one JSON-array column.
class CsvVisitor {
 public:
  explicit CsvVisitor(bool header) : header_(header) {}
  template <class X>
  void field(std::string_view name, X& x) {
    const std::string saved = prefix_;
    prefix_ += (prefix_.empty() ? "" : ".") + std::string(name);
    value(x);
    prefix_ = saved;
  }
  template <class X>
  void value(X& x) {
    if constexpr (std::is_same_v<X, bool> || std::is_enum_v<X> || std::is_arithmetic_v<X> ||
                  std::is_same_v<X, std::string> || dds::IsVector<X>::value) {
      if (header_) {
        cells_.push_back(prefix_);
        return;
      }
      if constexpr (std::is_same_v<X, bool>) {
        cells_.push_back(x ? "true" : "false");
      } else if constexpr (std::is_enum_v<X>) {
        cells_.emplace_back(msg::enum_name(x));
      } else if constexpr (std::is_floating_point_v<X>) {
        char b[40];
        std::snprintf(b, sizeof b, "%.17g", static_cast<double>(x));
        cells_.push_back(b);
      } else if constexpr (std::is_arithmetic_v<X>) {
        cells_.push_back(std::to_string(x));
      } else if constexpr (std::is_same_v<X, std::string>) {
        cells_.push_back(csv_quote(x));
      } else {
        util::JsonWriter w;
        dds::detail::JsonVisitor jv(w);
        jv.value(x);
        cells_.push_back(csv_quote(w.str()));
      }
    } else {
      msg::visit(*this, x);
    }
  }
  const std::vector<std::string>& cells() const { return cells_; }

 private:
  bool header_;
  std::string prefix_;
  std::vector<std::string> cells_;
};

template <class T>
std::string csv_row(T sample, bool header) {
  CsvVisitor v(header);
  msg::visit(v, sample);
  return util::join(v.cells(), ",");
}

}  // namespace

namespace {

// `taut export RUN --mcap FILE`: the whole recording as MCAP.
int export_whole_mcap(const util::Args& a) {
  if (a.has("topic") || a.has("csv") || a.has("json") || a.has("out")) {
    std::fprintf(stderr,
                 "taut export: --mcap writes every topic to its own FILE: drop --topic, "
                 "--csv, --json and --out\n");
    return 2;
  }
  try {
    const auto db = recording::open_recording(db_path(a.positionals().at(0)));
    const auto scene = bridge::mcap_scene(std::nullopt);
    const auto r = recording::export_mcap(*db, a.get("mcap"), a.has("no-scene") ? nullptr : &scene);
    std::printf("%s: %llu messages on %zu topics\n", a.get("mcap").c_str(),
                static_cast<unsigned long long>(r.messages), r.per_topic.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut export: %s\n", e.what());
    return 2;
  }
  return 0;
}

// `taut export RUN --topic T`: one topic's samples as CSV or JSON lines, to `emit`.
int export_topic(const recording::RecordingSource& db, const util::Args& a,
                 const dds::TopicSpec& spec, const std::function<void(const std::string&)>& emit) {
  const bool json = a.has("json");
  std::uint64_t rows = 0, undecodable = 0;
  dds::dispatch_type(spec.type_name, [&]<class T>(std::type_identity<T>) {
    if (!json) emit("reception_s,writer," + csv_row(T{}, true));
    db.for_each(std::string(spec.name), [&](const recording::Record& r) {
      T s;
      if (!dds::from_cdr(r.cdr, s)) {
        ++undecodable;
        return true;
      }
      char b[40];
      std::snprintf(b, sizeof b, "%.6f", r.reception_s);
      if (json) {
        emit("{\"reception_s\":" + std::string(b) + ",\"writer\":\"" + r.writer +
             "\",\"sample\":" + dds::to_json(s) + "}");
      } else {
        emit(std::string(b) + "," + r.writer + "," + csv_row(s, false));
      }
      ++rows;
      return true;
    });
  });
  std::fprintf(stderr, "taut export: %llu samples of %s\n", static_cast<unsigned long long>(rows),
               std::string(spec.name).c_str());
  if (undecodable == 0) return 0;
  std::fprintf(stderr, "taut export: %llu recorded payloads did not decode as %s\n",
               static_cast<unsigned long long>(undecodable), std::string(spec.type_name).c_str());
  return 1;
}

}  // namespace

int export_run(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("RUN", "run folder, or a recording (recording.sqlite, or an MCAP file)")
      .option("topic", "T", "topic to export, e.g. taut/vehicle_state (required unless --mcap)")
      .flag("csv", "comma-separated values with a header row (the default)")
      .flag("json", "one JSON object per line instead")
      .option("out", "FILE", "write here instead of stdout")
      .option("mcap", "FILE",
              "instead: the whole recording as MCAP (every topic, CDR as received, IDL "
              "schemas) with the scene channels of `taut bridge`, which Foxglove opens")
      .flag("no-scene", "--mcap: the recorded topics only, without the scene channels");
  if (int rc = parse_or_exit(a, args,
                             "taut export RUN --topic T [--csv|--json] [--out FILE] | "
                             "taut export RUN --mcap FILE",
                             "Writes one topic of a run's recording as CSV (reception time, "
                             "stamps, sequence, writer, then every field) or JSON lines; or the "
                             "whole recording as MCAP.",
                             false);
      rc >= 0) {
    return rc;
  }
  if (a.has("no-scene") && !a.has("mcap")) {
    std::fprintf(stderr, "taut export: --no-scene is an option of --mcap FILE\n");
    return 2;
  }
  if (a.has("mcap")) return export_whole_mcap(a);
  const std::string topic = a.get("topic");
  const auto* spec = dds::find_topic(topic);
  if (!spec) {
    std::fprintf(stderr,
                 "taut export: --topic: unknown topic '%s' (Taut topics: taut/vehicle_state, "
                 "taut/sonar_image, taut/obstacle_map, taut/planned_path, "
                 "taut/actuator_command, taut/mission_goal, taut/health)\n",
                 topic.c_str());
    return 2;
  }
  try {
    // The recording first: a RUN that cannot be read leaves an existing --out file alone.
    const auto db = recording::open_recording(db_path(a.positionals().at(0)));
    std::ofstream file;
    if (a.has("out")) {
      file.open(a.get("out"));
      if (!file) throw std::runtime_error("cannot write " + a.get("out"));
    }
    return export_topic(*db, a, *spec, [&](const std::string& line) {
      if (file.is_open()) {
        file << line << '\n';
      } else {
        std::fputs(line.c_str(), stdout);
        std::fputc('\n', stdout);
      }
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut export: %s\n", e.what());
    return 2;
  }
}

int replay_run(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("RUN", "run folder, or a recording (recording.sqlite, or an MCAP file)")
      .number("speed", "X", "replay X times as fast as recorded (wall time)", "1", 0.01, 1000.0)
      .option("topics", "T[,T]", "replay only these topics (default: all but taut/health)")
      .number("delay", "S",
              "wall seconds between creating the writers and the first sample, "
              "so readers can match",
              "1", 0.0, 60.0);
  if (int rc = parse_or_exit(a, args, "taut replay RUN [options]",
                             "Republishes a run's recording on a DDS domain with its recorded "
                             "timing, headers and stamps as they were, for monitors and "
                             "components to read.");
      rc >= 0) {
    return rc;
  }
  const double speed = a.get_double("speed");
  if (!(speed > 0)) {
    std::fprintf(stderr, "taut replay: --speed must be > 0\n");
    return 2;
  }
  std::vector<std::string> only = util::split(a.get("topics"), ',');
  only.erase(std::remove(only.begin(), only.end(), std::string()), only.end());
  for (const auto& t : only) {
    if (!dds::find_topic(t)) {
      std::fprintf(stderr, "taut replay: --topics: unknown topic '%s'\n", t.c_str());
      return 2;
    }
  }
  try {
    const auto db = recording::open_recording(db_path(a.positionals().at(0)));
    auto participant = tool_participant(a, "taut-replay");
    // One writer per recorded topic, made before the first sample so readers can match.
    std::map<std::string, std::function<bool(const recording::Record&)>> writers;
    std::vector<std::shared_ptr<void>> keep;
    for (const auto& t : db->topics()) {
      const auto* spec = dds::find_topic(t.topic);
      const bool wanted = only.empty() ? t.topic != dds::topics::kHealth.name
                                       : std::find(only.begin(), only.end(), t.topic) != only.end();
      if (!spec || !wanted) continue;
      dds::dispatch_type(spec->type_name, [&]<class T>(std::type_identity<T>) {
        auto w = std::make_shared<dds::Writer<T>>(*participant, *spec);
        keep.push_back(w);
        writers[t.topic] = [w](const recording::Record& rec) {
          T s;
          if (!dds::from_cdr(rec.cdr, s)) return false;
          return w->write_as_is(s, s.header().stamp_s());
        };
      });
    }
    runtime::StopSignal::wait_until(
        std::chrono::system_clock::now() +
            std::chrono::milliseconds(static_cast<long>(a.get_double("delay") * 1000)),
        [] { return false; });
    std::uint64_t sent = 0, failed = 0;
    double first_rx = -1;
    const auto t0 = std::chrono::steady_clock::now();
    db->for_each("", [&](const recording::Record& r) {
      if (runtime::StopSignal::requested()) return false;
      auto w = writers.find(r.topic);
      if (w == writers.end()) return true;
      if (first_rx < 0) first_rx = r.reception_s;
      const auto due = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>((r.reception_s - first_rx) / speed));
      runtime::StopSignal::wait_until(
          std::chrono::system_clock::now() + (due - std::chrono::steady_clock::now()),
          [] { return false; });
      (w->second(r) ? sent : failed)++;
      return true;
    });
    std::printf("taut replay: %llu samples republished%s\n", static_cast<unsigned long long>(sent),
                failed ? (", " + std::to_string(failed) + " failed").c_str() : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut replay: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace taut::cli
