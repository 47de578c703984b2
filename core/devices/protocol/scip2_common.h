#pragma once
// SCIP 2.0 (Hokuyo URG) pieces shared by the host codec (scip2_host.h) and the sensor side used by the
// simulator (scip2_device.h): line sums, the 6-bit character encodings, the message structs and a
// bounded line splitter. Pure: no I/O, no Qt.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace slamr::scip2 {

inline constexpr std::uint32_t kMinValidRange_mm = 20;  // smaller values are error codes, not distances
inline constexpr std::size_t kDataLineChars = 64;       // payload characters per data line
inline constexpr std::size_t kMaxLineLength = 256;      // longer lines are garbage (longest real: ~70)
inline constexpr std::size_t kMaxTagLength = 16;        // the optional ";tag" of a command

// ((sum of the bytes) & 0x3F) + 0x30: the check character appended to each status/data line.
char checksum(std::string_view text);
// `text` followed by its check character.
std::string withSum(std::string_view text);
// True when the last character of `line` is the sum of the rest, or (VV/PP/II form "KEY:value;s") of the
// rest without the ';' before it. Sensors differ here, so both are accepted, as urg_library does.
bool lineSumMatches(std::string_view line);

// Each character carries 6 bits (char - 0x30), big-endian. `chars` is 1..4; the value is masked to fit.
std::string encodeValue(std::uint32_t value, int chars);
// nullopt when empty, longer than 4, or a character is outside '0'..'o' (0x30..0x6F).
std::optional<std::uint32_t> decodeValue(std::string_view chars);

// Range readings below 20 mm are sensor error codes (no echo, too bright, ...): keep them, never use
// them as distances.
inline bool isRangeError(std::uint32_t range_mm) { return range_mm < kMinValidRange_mm; }
// Metres for a valid reading, 0 (LaserScan's no return) for an error code: the SI conversion the drivers use.
float rangeToMeters(std::uint32_t range_mm);

// Values encoded with `chars` characters each (clamped to the largest value that fits, 4095 for two
// characters), concatenated (before the split into lines).
std::string encodeRanges(std::span<const std::uint32_t> ranges_mm, int chars);
// Splits a data block into lines of 64 characters, each followed by its sum and LF.
std::string splitDataLines(std::string_view data);

// PP: the sensor's fixed parameters.
struct SensorParameters {
  std::string model;          // MODL, e.g. "URG-04LX(Hokuyo Automatic Co.,Ltd.)"
  int dmin_mm = 20;           // DMIN
  int dmax_mm = 5600;         // DMAX
  int ares = 1024;            // ARES: steps per full turn
  int amin = 44;              // AMIN: first measurable step
  int amax = 725;             // AMAX: last measurable step
  int afrt = 384;             // AFRT: step pointing forward
  int scan_rpm = 600;         // SCAN: motor speed

  // Bearing of `step` in the sensor frame, counter-clockwise from the front (step AFRT).
  double stepAngle_rad(double step) const;
  bool operator==(const SensorParameters&) const = default;
};
// The URG-04LX values (also the defaults above).
SensorParameters urg04lxParameters();

// VV: version strings, each without its trailing ';'.
struct VersionInfo {
  std::string vendor;    // VEND
  std::string product;   // PROD
  std::string firmware;  // FIRM
  std::string protocol;  // PROT
  std::string serial;    // SERI
  bool operator==(const VersionInfo&) const = default;
};

// II: run-time state, kept as the sensor's text.
struct StatusInfo {
  std::string model;         // MODL
  std::string laser;         // LASR, e.g. "OFF" / "ON"
  std::string scan_speed;    // SCSP, e.g. "Initial(600[rpm])"
  std::string measure_mode;  // MESM
  std::string bit_rate;      // SBPS
  std::string time;          // TIME
  std::string sensor_state;  // STAT, e.g. "Stable 000 no error."

  // urg_library treats "Stable 000 ..." as healthy.
  bool healthy() const { return sensor_state.starts_with("Stable 000"); }
  bool operator==(const StatusInfo&) const = default;
};

// The four measurement commands: G* one scan, M* streaming; *D 3-char values (18 bit), *S 2-char (12 bit).
enum class ScanCommand { GD, GS, MD, MS };
std::string_view commandName(ScanCommand command);
inline bool isStreaming(ScanCommand c) { return c == ScanCommand::MD || c == ScanCommand::MS; }
inline int charsPerValue(ScanCommand c) { return c == ScanCommand::GS || c == ScanCommand::MS ? 2 : 3; }

struct ScanRequest {
  ScanCommand command = ScanCommand::GD;
  int start_step = 44;   // 4 digits
  int end_step = 725;    // 4 digits
  int cluster = 1;       // 2 digits: adjacent steps merged into one value (0 is read as 1)
  int interval = 0;      // 1 digit, MD/MS only: scans skipped between two sent
  int count = 0;         // 2 digits, MD/MS only: scans to send (0 = forever); in replies: scans remaining

  // Number of values a reply carries.
  int valueCount() const;
  bool operator==(const ScanRequest&) const = default;
};

// The command text without tag or terminator: "GD0044072501", "MD0044072501000".
// Fields are clamped to their digit count.
std::string scanEcho(const ScanRequest& request);

// Parses the command part of a measurement line ("GD0044004601", tag already removed).
// The error value is the SCIP status the sensor answers: "0C" wrong length, "01" start not numeric,
// "02" end, "03" cluster, "06" interval, "07" count.
std::expected<ScanRequest, std::string> parseScanRequest(std::string_view command);

// Checks a request against the sensor's range; "" when acceptable, else the status code:
// "04" end step out of range (also start before AMIN), "05" end < start.
std::string validateScanRange(const ScanRequest& request, const SensorParameters& params);

// Splits a byte stream into lines. Accepts LF, CR and CRLF endings (CRLF is one ending, so "\r\n\r\n"
// still yields an empty line). A line longer than kMaxLineLength is dropped whole and reported through
// `overlong`; memory never grows past that bound.
class LineSplitter {
 public:
  struct Event {
    std::string line;      // without the terminator
    bool overlong = false; // the line was dropped for its length; `line` is empty, `dropped` says how much
    std::size_t dropped = 0;
  };

  // Appends the events of every line completed by `bytes` to `out`.
  void feed(std::string_view bytes, std::vector<Event>& out);
  void reset();
  // Characters stored for the line not yet terminated: never more than kMaxLineLength.
  std::size_t bufferedBytes() const { return m_line.size(); }

 private:
  std::string m_line;
  bool m_after_cr = false;
  bool m_overlong = false;
  std::size_t m_dropped = 0;
};

}  // namespace slamr::scip2
