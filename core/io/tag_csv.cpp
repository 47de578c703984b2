#include "core/io/tag_csv.h"

#include <map>
#include <optional>

#include "core/io/file_read.h"
#include "core/io/text_parse.h"

namespace slamr {

namespace {

constexpr std::string_view kHeader = "# slamr tags v";
constexpr std::string_view kColumns = "id,name,x_m,y_m,reads,last_seen_s";
constexpr std::size_t kMaxTagFileBytes = 16u << 20;
// Spreadsheets' "CSV UTF-8" starts the file with a byte-order mark; read as text it would prefix the first tag's ID.
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

std::string quoted(const std::string& field) {
  // A leading '#' is quoted too, or a row starting with that tag ID would read back as a comment (found by fuzzing).
  if (field.find_first_of(",\"\n\r") == std::string::npos && !field.starts_with('#')) return field;
  std::string out = "\"";
  for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// One line into fields; nullopt when a quote is left open.
std::optional<std::vector<std::string>> splitCsv(std::string_view line) {
  std::vector<std::string> fields(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      in_quotes = !in_quotes;
    } else if (c == ',' && !in_quotes) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (in_quotes) return std::nullopt;
  return fields;
}

std::string trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(" \t\r") - b + 1));
}

// The column line, or its first columns of a hand-written table ("id,name"): not a tag called "id".
bool isColumnLine(std::string_view t) { return t.starts_with("id,name") && kColumns.starts_with(t); }

// Fills `r` from a row, or says what is wrong with it.
std::optional<std::string> parseRow(const std::vector<std::string>& f, TagRecord& r) {
  if (f.size() < 2 || f.size() > 6) return "expected 2 to 6 fields, found " + std::to_string(f.size());
  r.tag_id = trimmed(f[0]);
  if (r.tag_id.empty()) return std::string("empty tag id");
  r.name = f[1];
  const std::string x = f.size() > 2 ? trimmed(f[2]) : "", y = f.size() > 3 ? trimmed(f[3]) : "";
  if (x.empty() != y.empty()) return std::string("x_m and y_m must both be given or both be empty");
  if (!x.empty()) {
    const auto px = parseFiniteDouble(x), py = parseFiniteDouble(y);
    if (!px || !py) return std::string("x_m/y_m are not numbers");
    r.has_position = true;
    r.x_m = *px;
    r.y_m = *py;
  }
  if (f.size() > 4 && !trimmed(f[4]).empty()) {
    const auto reads = parseInteger(trimmed(f[4]));
    if (!reads || *reads < 0 || *reads > 1'000'000'000) return std::string("reads is not a count");
    r.reads = static_cast<int>(*reads);
  }
  if (f.size() > 5 && !trimmed(f[5]).empty()) {
    const auto t = parseFiniteDouble(trimmed(f[5]));
    if (!t) return std::string("last_seen_s is not a number");
    r.last_seen_s = *t;
  }
  return std::nullopt;
}

}  // namespace

std::string formatTagCsv(const std::vector<TagRecord>& records) {
  std::string out = std::string(kHeader) + std::to_string(kTagCsvVersion) + "\n" + std::string(kColumns) + "\n";
  for (const TagRecord& r : records) {
    out += quoted(r.tag_id) + "," + quoted(r.name) + ",";
    out += r.has_position ? formatFixed(r.x_m, 4) + "," + formatFixed(r.y_m, 4) : std::string(",");
    out += "," + std::to_string(r.reads) + "," + formatFixed(r.last_seen_s, 3) + "\n";
  }
  return out;
}

Result<std::vector<TagRecord>> parseTagCsv(std::string_view text, const std::string& source, const LogSink& log,
                                           TagCsvStats* stats) {
  TagCsvStats local;
  TagCsvStats& st = stats ? *stats : local;
  std::vector<TagRecord> records;
  std::map<std::string, std::size_t> index;
  std::size_t line_number = 0;
  if (text.starts_with(kUtf8Bom)) text.remove_prefix(kUtf8Bom.size());
  while (!text.empty()) {
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    // CRLF (a spreadsheet's line ending) is one line end: its '\r' is not the last field's. The writer quotes a
    // field holding '\r', so a written line never ends in one.
    if (line.ends_with('\r')) line.remove_suffix(1);
    ++line_number;
    const std::string t = trimmed(line);
    if (t.rfind(kHeader, 0) == 0) {
      const auto v = parseInteger(t.substr(kHeader.size()));
      if (!v || *v > kTagCsvVersion) {
        return makeError(placeOf(source, line_number) + ": tag table version '" + t.substr(kHeader.size()) +
                         "' is newer than this program reads (" + std::to_string(kTagCsvVersion) + ")");
      }
      continue;
    }
    if (t.empty() || t[0] == '#' || isColumnLine(t)) continue;
    ++st.rows;
    TagRecord r;
    const auto fields = splitCsv(line);
    const auto problem = fields ? parseRow(*fields, r) : std::optional<std::string>("unterminated quote");
    if (problem) {
      ++st.malformed;
      logTo(log, LogLevel::Warning, placeOf(source, line_number) + ": " + *problem + "; row skipped");
      continue;
    }
    if (const auto it = index.find(r.tag_id); it != index.end()) {
      ++st.duplicates;
      records[it->second] = std::move(r);
      continue;
    }
    index.emplace(r.tag_id, records.size());
    records.push_back(std::move(r));
  }
  return records;
}

Result<std::vector<TagRecord>> readTagCsvFile(const std::string& path, const LogSink& log, TagCsvStats* stats) {
  auto bytes = readFileBytes(path, kMaxTagFileBytes);
  if (!bytes) return std::unexpected(bytes.error());
  return parseTagCsv(*bytes, path, log, stats);
}

}  // namespace slamr
