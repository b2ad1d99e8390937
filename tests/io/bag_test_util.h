#pragma once
// Builds rosbag2 sqlite3 files for tests (the schema rosbag2 writes, without its newer optional columns).
#include <sqlite3.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace lb::test {

struct Db3Topic {
  std::string name, type;
};
struct Db3Message {
  int topicIndex = 0;  // into the topics
  int64_t timestampNs = 0;
  std::vector<uint8_t> data;
};

inline void writeDb3(const std::string& path, const std::vector<Db3Topic>& topics,
                     const std::vector<Db3Message>& messages) {
  std::remove(path.c_str());
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) throw std::runtime_error("cannot create " + path);
  const auto exec = [&](const char* sql) {
    if (sqlite3_exec(db, sql, nullptr, nullptr, nullptr) != SQLITE_OK)
      throw std::runtime_error(sqlite3_errmsg(db));
  };
  exec(
      "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
      "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL)");
  exec(
      "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL, "
      "data BLOB NOT NULL)");
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO topics VALUES(?, ?, ?, 'cdr', '')", -1, &st, nullptr);
  for (size_t i = 0; i < topics.size(); ++i) {
    sqlite3_bind_int64(st, 1, int64_t(i + 1));
    sqlite3_bind_text(st, 2, topics[i].name.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 3, topics[i].type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_step(st);
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?, ?, ?)", -1, &st, nullptr);
  for (const Db3Message& m : messages) {
    sqlite3_bind_int64(st, 1, m.topicIndex + 1);
    sqlite3_bind_int64(st, 2, m.timestampNs);
    sqlite3_bind_blob(st, 3, m.data.data(), int(m.data.size()), SQLITE_TRANSIENT);
    sqlite3_step(st);
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
}

}  // namespace lb::test
