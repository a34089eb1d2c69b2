// Bytes from disk or memory, bounded: whole-file reads, gzip inflation with a size cap, size
// arithmetic that refuses overflow, and typed samples in either byte order. Every loader goes
// through these so that none reads past its buffer or allocates what the machine lacks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace psplat {

using Bytes = std::vector<std::uint8_t>;

Bytes readFileBytes(const std::string& path);

// The most bytes one loaded array may take: half the machine's physical memory.
std::size_t memoryLimitBytes();

// a * b, or Error "<origin>: <what> ... overflows" when it does not fit in size_t.
std::size_t checkedProduct(std::size_t a, std::size_t b, const std::string& origin, const std::string& what);
// Error "<origin>: <what> needs N bytes, more than ..." when bytes exceeds memoryLimitBytes().
void requireMemory(std::size_t bytes, const std::string& origin, const std::string& what);

bool isGzip(const std::uint8_t* data, std::size_t size);
// Inflate a gzip or zlib stream. With `exactSize`, the stream must hold exactly that many bytes;
// otherwise it may hold at most `maxSize`. Errors name `origin`.
Bytes inflateExact(const std::uint8_t* data, std::size_t size, std::size_t exactSize, const std::string& origin);
Bytes inflateBounded(const std::uint8_t* data, std::size_t size, std::size_t maxSize, const std::string& origin);
// Inflate a raw deflate stream (no gzip or zlib wrapper: a zip entry's data) of exactly
// `exactSize` bytes.
Bytes inflateRawExact(const std::uint8_t* data, std::size_t size, std::size_t exactSize, const std::string& origin);

enum class SampleType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
std::size_t sampleBytes(SampleType);
const char* toString(SampleType);
bool isFloat(SampleType);

// One sample at `data` (sampleBytes(type) bytes there) as a double, without float rounding.
double decodeSample(const std::uint8_t* data, SampleType type, bool bigEndian);

// Convert `count` samples starting at `data` to float. The caller has checked that
// count * sampleBytes(type) bytes are there. Float inputs that are NaN or Inf raise Error naming
// origin and the sample index.
std::vector<float> decodeSamples(const std::uint8_t* data, std::size_t count, SampleType type, bool bigEndian,
                                 const std::string& origin);

// Text header lines of a binary file: each up to '\n', a trailing '\r' dropped. position() is
// the first byte after the last line read, where the data of NRRD and PLY files begins.
class HeaderLines {
 public:
  HeaderLines(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool next(std::string& line);
  std::size_t position() const { return pos_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace psplat
