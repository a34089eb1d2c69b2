// The property list reader of plist.h: a recursive descent over the XML, depth-bounded, with
// character references decoded to UTF-8.
#include "scenes/loaders/plist.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>

#include <psplat/scene.h>
#include "scenes/loaders/header_fields.h"
#include "model/error.h"

namespace psplat::loaders::detail {
namespace {

class PlistParser {
 public:
  PlistParser(const std::uint8_t* data, std::size_t size, std::string where)
      : p_(reinterpret_cast<const char*>(data)), size_(size), where_(std::move(where)) {}

  PlistValue document() {
    if (size_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) pos_ = 3;
    skipMisc();
    const Tag root = openTag();
    if (root.name != "plist") fail("the root element is <" + shown(root.name) + ">, not <plist>");
    if (root.selfClosing) fail("<plist/> holds no value");
    skipMisc();
    PlistValue value = parseValue(0);
    skipMisc();
    closeTag("plist");
    skipMisc();
    if (pos_ != size_) fail("there is more after </plist>");
    return value;
  }

 private:
  struct Tag {
    std::string name;
    bool selfClosing = false;
  };

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(where_ + " is not a property list psplat reads: " + what + " (at byte " + std::to_string(pos_) + ")");
  }

  bool startsWith(const char* s) const {
    const std::size_t n = std::strlen(s);
    return size_ - pos_ >= n && std::memcmp(p_ + pos_, s, n) == 0;
  }

  void skipPast(const char* terminator, const char* what) {
    const std::size_t n = std::strlen(terminator);
    for (std::size_t i = pos_; i + n <= size_; ++i)
      if (std::memcmp(p_ + i, terminator, n) == 0) {
        pos_ = i + n;
        return;
      }
    fail(std::string(what) + " is not closed");
  }

  void skipSpace() {
    while (pos_ < size_ && (p_[pos_] == ' ' || p_[pos_] == '\t' || p_[pos_] == '\n' || p_[pos_] == '\r')) ++pos_;
  }

  // Whitespace, the XML declaration and processing instructions, comments and the DOCTYPE.
  void skipMisc() {
    for (;;) {
      skipSpace();
      if (startsWith("<?")) {
        skipPast("?>", "a processing instruction");
      } else if (startsWith("<!--")) {
        skipPast("-->", "a comment");
      } else if (startsWith("<!DOCTYPE")) {
        // To the '>' that closes it, past an internal subset in [ ] and quoted strings.
        bool inSubset = false;
        char quote = 0;
        for (pos_ += 9;; ++pos_) {
          if (pos_ >= size_) fail("the DOCTYPE is not closed");
          const char c = p_[pos_];
          if (quote) {
            if (c == quote) quote = 0;
          } else if (c == '"' || c == '\'') {
            quote = c;
          } else if (c == '[') {
            inSubset = true;
          } else if (c == ']') {
            inSubset = false;
          } else if (c == '>' && !inSubset) {
            ++pos_;
            break;
          }
        }
      } else {
        return;
      }
    }
  }

  static bool nameChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == ':' || c == '.';
  }

  Tag openTag() {
    if (pos_ >= size_ || p_[pos_] != '<') fail("an element was expected");
    ++pos_;
    Tag tag;
    while (pos_ < size_ && nameChar(p_[pos_])) tag.name += p_[pos_++];
    if (tag.name.empty()) fail("an element name was expected after '<'");
    // Attributes (plist version="1.0") are skipped.
    char quote = 0;
    for (;; ++pos_) {
      if (pos_ >= size_) fail("<" + shown(tag.name) + " is not closed by '>'");
      const char c = p_[pos_];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        tag.selfClosing = pos_ > 0 && p_[pos_ - 1] == '/';
        ++pos_;
        return tag;
      } else if (c == '<') {
        fail("<" + shown(tag.name) + " is not closed by '>'");
      }
    }
  }

  void closeTag(const std::string& name) {
    const std::string expected = "</" + name;
    if (!startsWith(expected.c_str())) fail("</" + name + "> was expected");
    pos_ += expected.size();
    skipSpace();
    if (pos_ >= size_ || p_[pos_] != '>') fail("</" + name + "> was expected");
    ++pos_;
  }

  void appendUtf8(std::string& out, unsigned long cp) {
    if (cp == 0 || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) fail("a character reference names no character");
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xc0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3f));
    } else if (cp < 0x10000) {
      out += char(0xe0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3f));
      out += char(0x80 | (cp & 0x3f));
    } else {
      out += char(0xf0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3f));
      out += char(0x80 | ((cp >> 6) & 0x3f));
      out += char(0x80 | (cp & 0x3f));
    }
  }

  // Character data up to the closing tag of `name`, references decoded.
  std::string text(const std::string& name) {
    std::string out;
    for (;;) {
      if (pos_ >= size_) fail("<" + name + "> is not closed");
      const char c = p_[pos_];
      if (c == '&') {
        const std::size_t semi = std::string(p_ + pos_, std::min<std::size_t>(size_ - pos_, 12)).find(';');
        if (semi == std::string::npos) fail("an '&' starts no character reference");
        const std::string ref(p_ + pos_ + 1, semi - 1);
        static const std::map<std::string, char> named = {
            {"lt", '<'}, {"gt", '>'}, {"amp", '&'}, {"quot", '"'}, {"apos", '\''}};
        if (const auto it = named.find(ref); it != named.end()) {
          out += it->second;
        } else if (ref.size() >= 2 && ref[0] == '#') {
          const bool hex = ref[1] == 'x';
          const std::string digits = ref.substr(hex ? 2 : 1);
          char* end = nullptr;
          const unsigned long cp = std::strtoul(digits.c_str(), &end, hex ? 16 : 10);
          if (digits.empty() || *end != '\0' || digits[0] == '-' || digits[0] == '+' || digits[0] == ' ')
            fail("\"&" + shown(ref) + ";\" is not a character reference");
          appendUtf8(out, cp);
        } else {
          fail("\"&" + shown(ref) + ";\" is not one of XML's predefined entities");
        }
        pos_ += semi + 1;
      } else if (c == '<') {
        if (startsWith("<![CDATA[")) {
          pos_ += 9;
          const std::size_t start = pos_;
          skipPast("]]>", "a CDATA section");
          out.append(p_ + start, pos_ - 3 - start);
        } else if (startsWith("<!--")) {
          skipPast("-->", "a comment");
        } else {
          closeTag(name);
          return out;
        }
      } else {
        out += c;
        ++pos_;
      }
    }
  }

  PlistValue parseValue(int depth) {
    if (depth > 64) fail("dicts and arrays nest more than 64 deep");
    const Tag tag = openTag();
    PlistValue v;
    using K = PlistValue::Kind;
    if (tag.name == "dict" || tag.name == "array") {
      const bool dict = tag.name == "dict";
      v.kind = dict ? K::Dict : K::Array;
      if (tag.selfClosing) return v;
      for (;;) {
        skipMisc();
        if (startsWith("</")) {
          closeTag(tag.name);
          return v;
        }
        if (dict) {
          const Tag key = openTag();
          if (key.name != "key") fail("a dict holds <" + shown(key.name) + "> where a <key> was expected");
          v.keys.push_back(key.selfClosing ? std::string() : text("key"));
          skipMisc();
        }
        v.items.push_back(parseValue(depth + 1));
      }
    }
    static const std::map<std::string, K> scalars = {{"string", K::String}, {"integer", K::Integer},
                                                      {"real", K::Real},     {"date", K::Date},
                                                      {"data", K::Data},     {"true", K::True},
                                                      {"false", K::False}};
    const auto it = scalars.find(tag.name);
    if (it == scalars.end()) fail("<" + shown(tag.name) + "> is not a property list element");
    v.kind = it->second;
    if (!tag.selfClosing) v.text = text(tag.name);
    if ((v.kind == K::True || v.kind == K::False) && !v.text.empty()) fail("<" + tag.name + "> holds text");
    return v;
  }

  const char* p_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string where_;
};

}  // namespace

std::string describe(const PlistValue& v) {
  switch (v.kind) {
    case PlistValue::Kind::Dict: return "a dict";
    case PlistValue::Kind::Array: {
      std::string s = "[";
      for (std::size_t i = 0; i < v.items.size() && i < 8; ++i) s += (i ? ", " : "") + describe(v.items[i]);
      return s + (v.items.size() > 8 ? ", ...]" : "]");
    }
    case PlistValue::Kind::String: return "\"" + shown(v.text) + "\"";
    case PlistValue::Kind::True: return "true";
    case PlistValue::Kind::False: return "false";
    case PlistValue::Kind::Date: return "the date " + shown(v.text);
    case PlistValue::Kind::Data: return "data";
    case PlistValue::Kind::Integer:
    case PlistValue::Kind::Real: return shown(v.text);
  }
  return "?";
}

PlistValue parsePlist(const std::uint8_t* data, std::size_t size, const std::string& where) {
  return PlistParser(data, size, where).document();
}

}  // namespace psplat::loaders::detail
