#include "common/recording/run_db.hpp"

#include <sqlite3.h>
#include <sys/stat.h>

namespace taut::recording {

namespace {
constexpr const char* kSchemaVersion = "1";

struct Stmt {
  sqlite3_stmt* s = nullptr;
  ~Stmt() { sqlite3_finalize(s); }
};
}  // namespace

void RunDb::fail(const std::string& what) const {
  throw DbError(path_ + ": " + what + (db_ ? std::string(": ") + sqlite3_errmsg(db_) : ""));
}

void RunDb::exec(const char* sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "?";
    sqlite3_free(err);
    throw DbError(path_ + ": " + msg);
  }
}

RunDb::RunDb(const std::string& path, Mode mode) : path_(path) {
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (mode == Mode::kCreate && exists) throw DbError(path + ": already exists; not overwritten");
  if (mode == Mode::kRead && !exists) throw DbError(path + ": no such file");
  const int flags =
      mode == Mode::kCreate ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    fail(mode == Mode::kCreate ? "cannot create" : "cannot open");
  }
  if (mode == Mode::kCreate) {
    // 64 KiB pages: a 128 KB sonar image is 2 page writes instead of 32 (set before WAL,
    // which fixes the page size). The WAL is checkpointed every 64 pages (4 MiB, as SQLite's
    // default of 1000 4 KiB pages), not every 64 MiB: each checkpoint is short.
    exec(
        "PRAGMA page_size=65536; PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;"
        "PRAGMA wal_autocheckpoint=64;"
        "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
        "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT UNIQUE, type TEXT);"
        "CREATE TABLE samples(id INTEGER PRIMARY KEY, topic_id INTEGER, reception_s REAL,"
        " stamp_s REAL, source_stamp_s REAL, seq INTEGER, writer TEXT, cdr BLOB);"
        "CREATE INDEX samples_topic ON samples(topic_id, id);");
    set_meta("taut_recording", kSchemaVersion);
    if (sqlite3_prepare_v2(db_,
                           "INSERT INTO samples(topic_id, reception_s, stamp_s, source_stamp_s,"
                           " seq, writer, cdr) VALUES(?,?,?,?,?,?,?)",
                           -1, &insert_, nullptr) != SQLITE_OK) {
      fail("cannot prepare insert");
    }
  } else {
    std::string version;
    try {
      version = meta("taut_recording");
    } catch (const DbError&) {
      throw DbError(path + ": not a Taut recording (no meta table)");
    }
    if (version.empty()) throw DbError(path + ": not a Taut recording (no taut_recording key)");
    if (version != kSchemaVersion) {
      throw DbError(path + ": recording schema " + version + ", this build reads " +
                    kSchemaVersion);
    }
  }
}

RunDb::~RunDb() {
  try {
    commit();
  } catch (const DbError&) {
  }
  sqlite3_finalize(insert_);
  // A finished recording is one file: the write-ahead log goes back into it, and readers
  // (read-only, which could not remove a log of their own) then need none.
  if (insert_) sqlite3_exec(db_, "PRAGMA journal_mode=DELETE;", nullptr, nullptr, nullptr);
  sqlite3_close(db_);
}

int RunDb::topic_id(const std::string& topic, const std::string& type) {
  auto it = topic_ids_.find(topic);
  if (it != topic_ids_.end()) return it->second;
  Stmt s;
  sqlite3_prepare_v2(db_, "INSERT INTO topics(name, type) VALUES(?, ?)", -1, &s.s, nullptr);
  sqlite3_bind_text(s.s, 1, topic.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.s, 2, type.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.s) != SQLITE_DONE) fail("cannot add topic " + topic);
  const int id = static_cast<int>(sqlite3_last_insert_rowid(db_));
  topic_ids_[topic] = id;
  return id;
}

void RunDb::insert(const Record& r) {
  if (!insert_) fail("opened read-only");
  if (!in_transaction_) {
    exec("BEGIN");
    in_transaction_ = true;
  }
  const int id = topic_id(r.topic, r.type);
  sqlite3_reset(insert_);
  sqlite3_bind_int(insert_, 1, id);
  sqlite3_bind_double(insert_, 2, r.reception_s);
  sqlite3_bind_double(insert_, 3, r.stamp_s);
  sqlite3_bind_double(insert_, 4, r.source_stamp_s);
  sqlite3_bind_int64(insert_, 5, static_cast<sqlite3_int64>(r.seq));
  sqlite3_bind_text(insert_, 6, r.writer.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_blob(insert_, 7, r.cdr.data(), static_cast<int>(r.cdr.size()), SQLITE_STATIC);
  if (sqlite3_step(insert_) != SQLITE_DONE) fail("cannot insert a sample of " + r.topic);
}

void RunDb::commit() {
  if (in_transaction_) {
    in_transaction_ = false;
    exec("COMMIT");
  }
}

void RunDb::set_meta(const std::string& key, const std::string& value) {
  Stmt s;
  sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)", -1, &s.s,
                     nullptr);
  sqlite3_bind_text(s.s, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.s, 2, value.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.s) != SQLITE_DONE) fail("cannot set meta " + key);
}

std::string RunDb::meta(const std::string& key, const std::string& fallback) const {
  Stmt s;
  if (sqlite3_prepare_v2(db_, "SELECT value FROM meta WHERE key = ?", -1, &s.s, nullptr) !=
      SQLITE_OK) {
    fail("cannot read meta");
  }
  sqlite3_bind_text(s.s, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.s) == SQLITE_ROW) {
    const auto* t = sqlite3_column_text(s.s, 0);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  return fallback;
}

std::map<std::string, std::string> RunDb::all_meta() const {
  std::map<std::string, std::string> out;
  Stmt s;
  sqlite3_prepare_v2(db_, "SELECT key, value FROM meta", -1, &s.s, nullptr);
  while (sqlite3_step(s.s) == SQLITE_ROW) {
    const auto* k = sqlite3_column_text(s.s, 0);
    const auto* v = sqlite3_column_text(s.s, 1);
    out[k ? reinterpret_cast<const char*>(k) : ""] = v ? reinterpret_cast<const char*>(v) : "";
  }
  return out;
}

std::vector<TopicCount> RunDb::topics() const {
  std::vector<TopicCount> out;
  Stmt s;
  sqlite3_prepare_v2(db_,
                     "SELECT t.name, t.type, COUNT(s.id) FROM topics t LEFT JOIN samples s"
                     " ON s.topic_id = t.id GROUP BY t.id ORDER BY t.name",
                     -1, &s.s, nullptr);
  while (sqlite3_step(s.s) == SQLITE_ROW) {
    TopicCount c;
    c.topic = reinterpret_cast<const char*>(sqlite3_column_text(s.s, 0));
    c.type = reinterpret_cast<const char*>(sqlite3_column_text(s.s, 1));
    c.samples = static_cast<std::uint64_t>(sqlite3_column_int64(s.s, 2));
    out.push_back(std::move(c));
  }
  return out;
}

void RunDb::for_each(const std::string& topic, const std::function<bool(const Record&)>& f,
                     const std::string& skip_payload_of) const {
  Stmt s;
  const std::string sql =
      std::string(
          "SELECT t.name, t.type, s.reception_s, s.stamp_s, s.source_stamp_s, s.seq,"
          " s.writer, CASE WHEN t.name = ?1 THEN NULL ELSE s.cdr END FROM samples s"
          " JOIN topics t ON s.topic_id = t.id") +
      (topic.empty() ? "" : " WHERE t.name = ?2") + " ORDER BY s.id";
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s.s, nullptr) != SQLITE_OK) {
    fail("cannot read samples");
  }
  sqlite3_bind_text(s.s, 1, skip_payload_of.c_str(), -1, SQLITE_TRANSIENT);
  if (!topic.empty()) sqlite3_bind_text(s.s, 2, topic.c_str(), -1, SQLITE_TRANSIENT);
  Record r;
  int rc;
  while ((rc = sqlite3_step(s.s)) == SQLITE_ROW) {
    r.topic = reinterpret_cast<const char*>(sqlite3_column_text(s.s, 0));
    r.type = reinterpret_cast<const char*>(sqlite3_column_text(s.s, 1));
    r.reception_s = sqlite3_column_double(s.s, 2);
    r.stamp_s = sqlite3_column_double(s.s, 3);
    r.source_stamp_s = sqlite3_column_double(s.s, 4);
    r.seq = static_cast<std::uint64_t>(sqlite3_column_int64(s.s, 5));
    const auto* w = sqlite3_column_text(s.s, 6);
    r.writer = w ? reinterpret_cast<const char*>(w) : "";
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(s.s, 7));
    const int n = sqlite3_column_bytes(s.s, 7);
    if (blob) {
      r.cdr.assign(blob, blob + n);
    } else {
      r.cdr.clear();
    }
    if (!f(r)) return;
  }
  if (rc != SQLITE_DONE) fail("reading samples failed");
}

}  // namespace taut::recording
