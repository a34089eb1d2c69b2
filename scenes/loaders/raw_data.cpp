#include "scenes/loaders/raw_data.h"

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include <zlib.h>

#include <psplat/scene.h>
#include "model/error.h"

namespace psplat {

Bytes readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path + ": cannot be opened for reading");
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(path + ": cannot tell the file's size");
  requireMemory(std::size_t(size), path, "the file");
  Bytes bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    throw Error(path + ": reading failed after " + std::to_string(in.gcount()) + " of " + std::to_string(size) +
                " bytes");
  return bytes;
}

std::size_t memoryLimitBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || pageSize <= 0) return std::size_t(4) << 30;
  return std::size_t(pages) / 2 * std::size_t(pageSize);
}

std::size_t checkedProduct(std::size_t a, std::size_t b, const std::string& origin, const std::string& what) {
  if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a)
    throw Error(origin + ": " + what + " (" + std::to_string(a) + " x " + std::to_string(b) +
                ") overflows a 64-bit size");
  return a * b;
}

void requireMemory(std::size_t bytes, const std::string& origin, const std::string& what) {
  const std::size_t limit = memoryLimitBytes();
  if (bytes > limit)
    throw Error(origin + ": " + what + " needs " + std::to_string(bytes) + " bytes, more than the " +
                std::to_string(limit) + " bytes (half this machine's memory) psplat allows one array");
}

bool isGzip(const std::uint8_t* data, std::size_t size) { return size >= 2 && data[0] == 0x1f && data[1] == 0x8b; }

namespace {

struct InflateStream {
  z_stream z{};
  InflateStream(int windowBits, const std::string& origin) {
    if (inflateInit2(&z, windowBits) != Z_OK) throw Error(origin + ": zlib could not start inflating");
  }
  ~InflateStream() { inflateEnd(&z); }
};

// Inflate into `out`, growing it up to `cap` bytes (what `capMeans`, for the message); returns the
// bytes produced.
// When the room is used up, one probe byte tells whether the stream ends there or holds more.
// `windowBits` as zlib's inflateInit2 takes it: 15 + 32 for a gzip or zlib stream, -15 for raw
// deflate (a zip entry).
std::size_t inflateInto(const std::uint8_t* data, std::size_t size, Bytes& out, std::size_t cap,
                        const char* capMeans, int windowBits, const std::string& origin) {
  InflateStream stream(windowBits, origin);
  z_stream& z = stream.z;
  std::size_t produced = 0, consumed = 0;
  std::uint8_t probe = 0;
  for (;;) {
    bool probing = false;
    if (produced == out.size()) {
      if (out.size() < cap)
        out.resize(std::min(cap, std::max<std::size_t>(out.size() * 2, std::size_t(1) << 16)));
      else
        probing = true;
    }
    const uInt inChunk = uInt(std::min<std::size_t>(size - consumed, 1u << 30));
    const uInt outChunk = probing ? 1 : uInt(std::min<std::size_t>(out.size() - produced, 1u << 30));
    z.next_in = const_cast<Bytef*>(data + consumed);
    z.avail_in = inChunk;
    z.next_out = probing ? &probe : out.data() + produced;
    z.avail_out = outChunk;
    const int rc = inflate(&z, Z_NO_FLUSH);
    consumed += inChunk - z.avail_in;
    if (probing && z.avail_out == 0)
      throw Error(origin + ": the compressed data holds more than " + std::to_string(cap) + " bytes, " + capMeans);
    if (!probing) produced += outChunk - z.avail_out;
    if (rc == Z_STREAM_END) return produced;
    if (rc == Z_BUF_ERROR && consumed == size)
      throw Error(origin + ": the compressed data ends early, after " + std::to_string(produced) + " bytes");
    if (rc != Z_OK && rc != Z_BUF_ERROR)
      throw Error(origin + ": the compressed data is corrupt (zlib: " + (z.msg ? z.msg : "error") + ")");
  }
}

Bytes inflateExactWith(const std::uint8_t* data, std::size_t size, std::size_t exactSize, int windowBits,
                       const std::string& origin) {
  // Grown as the stream delivers, so a small file claiming a huge size allocates little.
  Bytes out;
  const std::size_t produced = inflateInto(data, size, out, exactSize, "more than the header says", windowBits, origin);
  out.resize(produced);
  if (produced != exactSize)
    throw Error(origin + ": the compressed data holds " + std::to_string(produced) + " bytes, but the header says " +
                std::to_string(exactSize));
  return out;
}

}  // namespace

Bytes inflateExact(const std::uint8_t* data, std::size_t size, std::size_t exactSize, const std::string& origin) {
  return inflateExactWith(data, size, exactSize, 15 + 32, origin);
}

Bytes inflateRawExact(const std::uint8_t* data, std::size_t size, std::size_t exactSize, const std::string& origin) {
  return inflateExactWith(data, size, exactSize, -15, origin);
}

Bytes inflateBounded(const std::uint8_t* data, std::size_t size, std::size_t maxSize, const std::string& origin) {
  Bytes out;
  out.resize(inflateInto(data, size, out, maxSize, "more than psplat allows one array", 15 + 32, origin));
  return out;
}

std::size_t sampleBytes(SampleType t) {
  switch (t) {
    case SampleType::Int8: case SampleType::UInt8: return 1;
    case SampleType::Int16: case SampleType::UInt16: return 2;
    case SampleType::Int32: case SampleType::UInt32: case SampleType::Float32: return 4;
    case SampleType::Float64: return 8;
  }
  return 1;
}

const char* toString(SampleType t) {
  switch (t) {
    case SampleType::Int8: return "int8";
    case SampleType::UInt8: return "uint8";
    case SampleType::Int16: return "int16";
    case SampleType::UInt16: return "uint16";
    case SampleType::Int32: return "int32";
    case SampleType::UInt32: return "uint32";
    case SampleType::Float32: return "float";
    case SampleType::Float64: return "double";
  }
  return "?";
}

bool isFloat(SampleType t) { return t == SampleType::Float32 || t == SampleType::Float64; }

namespace {
template <typename T>
T load(const std::uint8_t* p, bool swap) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

template <typename T>
void decodeAll(const std::uint8_t* data, std::size_t count, bool swap, std::vector<float>& out) {
  for (std::size_t i = 0; i < count; ++i) out[i] = float(load<T>(data + i * sizeof(T), swap));
}
}  // namespace

double decodeSample(const std::uint8_t* data, SampleType type, bool bigEndian) {
  std::uint8_t b[8] = {};
  const std::size_t n = sampleBytes(type);
  std::memcpy(b, data, n);
  if (bigEndian != (std::endian::native == std::endian::big))
    for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
  switch (type) {
    case SampleType::Int8: return double(std::int8_t(b[0]));
    case SampleType::UInt8: return double(b[0]);
    case SampleType::Int16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case SampleType::UInt16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case SampleType::Int32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case SampleType::UInt32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case SampleType::Float32: { float v; std::memcpy(&v, b, 4); return v; }
    case SampleType::Float64: { double v; std::memcpy(&v, b, 8); return v; }
  }
  return 0.0;
}

std::vector<float> decodeSamples(const std::uint8_t* data, std::size_t count, SampleType type, bool bigEndian,
                                 const std::string& origin) {
  const bool swap = bigEndian != (std::endian::native == std::endian::big);
  std::vector<float> out(count);
  switch (type) {
    case SampleType::Int8: decodeAll<std::int8_t>(data, count, false, out); break;
    case SampleType::UInt8: decodeAll<std::uint8_t>(data, count, false, out); break;
    case SampleType::Int16: decodeAll<std::int16_t>(data, count, swap, out); break;
    case SampleType::UInt16: decodeAll<std::uint16_t>(data, count, swap, out); break;
    case SampleType::Int32: decodeAll<std::int32_t>(data, count, swap, out); break;
    case SampleType::UInt32: decodeAll<std::uint32_t>(data, count, swap, out); break;
    case SampleType::Float32: decodeAll<float>(data, count, swap, out); break;
    case SampleType::Float64:
      for (std::size_t i = 0; i < count; ++i) {
        const double v = load<double>(data + i * 8, swap);
        if (!std::isfinite(v))
          throw Error(origin + ": sample " + std::to_string(i) + " is " + (std::isnan(v) ? "NaN" : "infinite") +
                      "; every sample must be finite");
        if (std::fabs(v) > std::numeric_limits<float>::max())
          throw Error(origin + ": sample " + std::to_string(i) + " (" + std::to_string(v) +
                      ") is beyond the float range psplat classifies in");
        out[i] = float(v);
      }
      break;
  }
  if (type == SampleType::Float32)
    for (std::size_t i = 0; i < count; ++i)
      if (!std::isfinite(out[i]))
        throw Error(origin + ": sample " + std::to_string(i) + " is " + (std::isnan(out[i]) ? "NaN" : "infinite") +
                    "; every sample must be finite");
  return out;
}

bool HeaderLines::next(std::string& line) {
  if (pos_ >= size_) return false;
  std::size_t end = pos_;
  while (end < size_ && data_[end] != '\n') ++end;
  line.assign(reinterpret_cast<const char*>(data_ + pos_), end - pos_);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  pos_ = end < size_ ? end + 1 : size_;
  return true;
}

}  // namespace psplat
