#include "tests/support/capture_file.h"

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace monitor {
namespace {

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

// Inflates every gzip member in `bytes`; on a corrupt stream keeps what came out.
std::string gunzip(std::string_view bytes, std::string* error) {
  std::string out;
  z_stream z{};
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) {
    if (error) *error = "zlib: inflateInit2 failed";
    return out;
  }
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  char chunk[1 << 16];
  for (;;) {
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    const int rc = inflate(&z, Z_NO_FLUSH);
    out.append(chunk, sizeof chunk - z.avail_out);
    if (rc == Z_STREAM_END) {
      if (z.avail_in == 0) break;
      inflateReset(&z);  // a concatenated member follows
      continue;
    }
    if (rc == Z_BUF_ERROR && z.avail_in == 0) {
      if (error) *error = "gzip stream truncated after " + std::to_string(z.total_in) + " bytes";
      break;
    }
    if (rc != Z_OK) {
      if (error)
        *error = "gzip data corrupt at compressed byte " + std::to_string(z.total_in) + ": " +
                 (z.msg ? z.msg : "unknown");
      break;
    }
  }
  inflateEnd(&z);
  return out;
}

std::optional<std::string> read_file(const std::string& path, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "cannot open '" + path + "'";
    return std::nullopt;
  }
  std::ostringstream s;
  s << in.rdbuf();
  return std::move(s).str();
}

std::string stem_of(const std::string& bin_path) {
  for (const char* suffix : {".bin.gz", ".bin"}) {
    const std::size_t n = std::strlen(suffix);
    if (bin_path.size() > n && bin_path.compare(bin_path.size() - n, n, suffix) == 0)
      return bin_path.substr(0, bin_path.size() - n);
  }
  return bin_path;
}

bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

}  // namespace

std::optional<std::string> read_maybe_gzip_file(const std::string& path, std::string* error) {
  auto raw = read_file(path, error);
  if (!raw || !is_gzip(*raw)) return raw;
  std::string gz_error;
  std::string plain = gunzip(*raw, &gz_error);
  if (!gz_error.empty()) {
    if (error) *error = "'" + path + "': " + gz_error;
    return std::nullopt;
  }
  return plain;
}

CaptureLoad parse_capture_bytes(std::string_view bytes) {
  CaptureLoad load;
  std::string plain_storage;
  if (is_gzip(bytes)) {
    std::string gz_error;
    plain_storage = gunzip(bytes, &gz_error);
    if (!gz_error.empty()) load.error = gz_error;
    bytes = plain_storage;
  }
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    if (bytes.size() - pos < 4) {
      load.error = "record " + std::to_string(load.records.size()) + " at byte " +
                   std::to_string(pos) + ": length field cut short";
      break;
    }
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + pos);
    const std::uint32_t length = p[0] | (p[1] << 8) | (p[2] << 16) | (std::uint32_t{p[3]} << 24);
    if (length > bytes.size() - pos - 4) {
      load.error = "record " + std::to_string(load.records.size()) + " at byte " +
                   std::to_string(pos) + ": length " + std::to_string(length) +
                   " runs past the end of the data";
      break;
    }
    CaptureRecord record;
    record.bytes.assign(bytes.substr(pos + 4, length));
    load.records.push_back(std::move(record));
    pos += 4 + std::size_t{length};
  }
  return load;
}

CaptureLoad load_capture(const std::string& bin_path) {
  std::string error;
  const auto raw = read_file(bin_path, &error);
  if (!raw) return CaptureLoad{{}, error};
  CaptureLoad load = parse_capture_bytes(*raw);
  if (load.error) load.error = "'" + bin_path + "': " + *load.error;

  const std::string meta_path = stem_of(bin_path) + ".jsonl.gz";
  if (!file_exists(meta_path)) return load;
  const auto meta = read_maybe_gzip_file(meta_path, &error);
  if (!meta) {
    if (!load.error) load.error = error;
    return load;
  }
  std::istringstream lines(*meta);
  std::string line;
  std::size_t index = 0;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    const std::string where = "'" + meta_path + "' line " + std::to_string(index + 1);
    if (j.is_discarded() || !j.is_object()) {
      if (!load.error) load.error = where + ": not a JSON object";
      break;
    }
    if (index >= load.records.size()) {
      if (!load.error) load.error = where + ": more metadata lines than records";
      break;
    }
    CaptureRecord& r = load.records[index];
    if (j.contains("len") && j["len"].is_number_unsigned() &&
        j["len"].get<std::size_t>() != r.bytes.size() && !load.error)
      load.error = where + ": len " + std::to_string(j["len"].get<std::size_t>()) +
                   " but the record holds " + std::to_string(r.bytes.size()) + " bytes";
    if (j.contains("t") && j["t"].is_number()) r.t = j["t"].get<double>();
    if (j.contains("port") && j["port"].is_number_integer()) r.port = j["port"].get<int>();
    if (j.contains("tok") && j["tok"].is_string()) r.tok = j["tok"].get<std::string>();
    if (j.contains("time") && j["time"].is_number_integer()) r.cycle = j["time"].get<int>();
    ++index;
  }
  return load;
}

std::vector<CaptureSend> load_capture_sends(const std::string& path, std::string* error) {
  std::vector<CaptureSend> sends;
  const auto text = read_maybe_gzip_file(path, error);
  if (!text) return sends;
  std::istringstream lines(*text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("data") || !j["data"].is_string()) {
      if (error) *error = "'" + path + "' line " + std::to_string(number) + ": not a send record";
      break;
    }
    CaptureSend s;
    s.data = j["data"].get<std::string>();
    if (j.contains("t") && j["t"].is_number()) s.t = j["t"].get<double>();
    if (j.contains("cycle") && j["cycle"].is_number_integer()) s.cycle = j["cycle"].get<int>();
    if (j.contains("to_port") && j["to_port"].is_number_integer())
      s.to_port = j["to_port"].get<int>();
    sends.push_back(std::move(s));
  }
  return sends;
}

}  // namespace monitor
