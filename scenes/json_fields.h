// Strict reading of JSON scene fields: every wrong type, missing field or unknown key becomes a
// psplat::Error naming the file, the field path and the value found.
#pragma once

#include <initializer_list>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <psplat/scene.h>

namespace psplat {

class JsonFields {
 public:
  // `origin` is the file name for messages; `path` the dotted path of `object` ("camera").
  JsonFields(const nlohmann::json& object, std::string origin, std::string path);

  bool has(const char* key) const;
  // Throw for any key not in `known` (catches typos such as "camra").
  void allowOnly(std::initializer_list<const char*> known) const;

  double number(const char* key) const;
  double number(const char* key, double fallback) const;
  double positive(const char* key, double fallback) const;  // finite and > 0
  std::uint32_t count(const char* key, std::uint32_t fallback, std::uint32_t min, std::uint32_t max) const;
  std::string string(const char* key) const;
  std::string string(const char* key, const std::string& fallback) const;
  bool boolean(const char* key, bool fallback) const;
  glm::dvec3 vec3(const char* key) const;
  glm::dvec3 vec3(const char* key, const glm::dvec3& fallback) const;
  JsonFields object(const char* key) const;
  const nlohmann::json& array(const char* key) const;
  const nlohmann::json& raw(const char* key) const;

  std::string where(const char* key) const;  // "file: field a.b"
  std::string describe(const nlohmann::json& value) const;  // short text of a value
  [[noreturn]] void fail(const char* key, const std::string& problem) const;

  const std::string& origin() const { return origin_; }
  const std::string& path() const { return path_; }

 private:
  const nlohmann::json& object_;
  std::string origin_;
  std::string path_;
};

// A vec3 from a JSON value (array of 3 finite numbers), or Error naming `where`.
glm::dvec3 jsonVec3(const nlohmann::json& value, const std::string& where);

}  // namespace psplat
