#include "app/viewer/script.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include "model/error.h"

namespace psplat {
namespace {

struct LineReader {
  const std::string& origin;
  int line;
  std::vector<std::string> words;

  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(origin + " line " + std::to_string(line) + ": " + problem);
  }
  void expectWords(std::size_t n, const char* form) const {
    if (words.size() != n) fail("\"" + words[0] + "\" takes the form \"" + form + "\"");
  }
  long integer(std::size_t i, long min, long max) const {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(words[i].c_str(), &end, 10);
    if (*end != '\0' || errno == ERANGE || v < min || v > max)
      fail(words[0] + " expects a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "], got \"" +
           words[i] + "\"");
    return v;
  }
  double number(std::size_t i) const {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(words[i].c_str(), &end);
    if (*end != '\0' || errno == ERANGE || !std::isfinite(v))
      fail(words[0] + " expects a finite number, got \"" + words[i] + "\"");
    return v;
  }
  char key(std::size_t i) const {
    const std::string& k = words[i];
    if (k == "escape") return 27;
    if (k.size() == 1 && ((k[0] >= 'a' && k[0] <= 'z') || (k[0] >= '0' && k[0] <= '9'))) return k[0];
    if (k.size() == 1 && k[0] >= 'A' && k[0] <= 'Z') return char(k[0] - 'A' + 'a');
    fail("\"" + k + "\" is not a key name; name a letter, a digit or escape");
  }
};

}  // namespace

bool isMovementKey(char key) {
  return key == 'w' || key == 'a' || key == 's' || key == 'd' || key == 'q' || key == 'e';
}

std::vector<ScriptStep> parseScript(const std::string& text, const std::string& origin) {
  std::vector<ScriptStep> steps;
  std::istringstream in(text);
  std::string raw;
  int lineNumber = 0;
  while (std::getline(in, raw)) {
    ++lineNumber;
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.erase(hash);
    LineReader r{origin, lineNumber, {}};
    std::istringstream words(raw);
    for (std::string w; words >> w;) r.words.push_back(w);
    if (r.words.empty()) continue;
    ScriptStep s;
    s.line = lineNumber;
    const std::string& command = r.words[0];
    if (command == "frames") {
      r.expectWords(2, "frames N");
      s.kind = ScriptStep::Kind::Frames;
      s.count = int(r.integer(1, 1, 1000000));
    } else if (command == "key") {
      r.expectWords(2, "key K");
      s.kind = ScriptStep::Kind::Key;
      s.key = r.key(1);
    } else if (command == "hold") {
      r.expectWords(3, "hold K N");
      s.kind = ScriptStep::Kind::Hold;
      s.key = r.key(1);
      if (!isMovementKey(s.key)) r.fail("hold takes a movement key (w, a, s, d, q or e), not \"" + r.words[1] + "\"");
      s.count = int(r.integer(2, 1, 1000000));
    } else if (command == "look") {
      r.expectWords(3, "look DX DY");
      s.kind = ScriptStep::Kind::Look;
      s.dx = r.number(1);
      s.dy = r.number(2);
    } else if (command == "wheel") {
      r.expectWords(2, "wheel N");
      s.kind = ScriptStep::Kind::Wheel;
      s.count = int(r.integer(1, -100, 100));
    } else if (command == "size") {
      r.expectWords(2, "size WxH");
      s.kind = ScriptStep::Kind::Size;
      const std::string& v = r.words[1];
      const auto x = v.find('x');
      if (x == std::string::npos) r.fail("size expects WIDTHxHEIGHT such as 96x72, got \"" + v + "\"");
      r.words = {"size", v.substr(0, x), v.substr(x + 1)};
      s.size = {std::uint32_t(r.integer(1, 1, 16384)), std::uint32_t(r.integer(2, 1, 16384))};
    } else if (command == "screenshot") {
      r.expectWords(2, "screenshot PATH");
      s.kind = ScriptStep::Kind::Screenshot;
      s.path = r.words[1];
    } else {
      r.fail("unknown command \"" + command + "\"; the commands are frames, key, hold, look, wheel, size and screenshot");
    }
    steps.push_back(s);
  }
  if (steps.empty()) throw Error(origin + ": the script has no commands");
  return steps;
}

std::vector<ScriptStep> readScript(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be opened for reading");
  std::stringstream text;
  text << in.rdbuf();
  return parseScript(text.str(), path);
}

}  // namespace psplat
