#include "scenes/json_fields.h"

#include <cmath>
#include <limits>
#include "model/error.h"

namespace psplat {

JsonFields::JsonFields(const nlohmann::json& object, std::string origin, std::string path)
    : object_(object), origin_(std::move(origin)), path_(std::move(path)) {
  if (!object_.is_object())
    throw Error(origin_ + ": " + (path_.empty() ? std::string("the scene") : "field " + path_) +
                " must be a JSON object, got " + describe(object_));
}

std::string JsonFields::describe(const nlohmann::json& value) const {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

std::string JsonFields::where(const char* key) const {
  return origin_ + ": field " + (path_.empty() ? std::string(key) : path_ + "." + key);
}

void JsonFields::fail(const char* key, const std::string& problem) const {
  throw Error(where(key) + " " + problem);
}

bool JsonFields::has(const char* key) const { return object_.contains(key); }

void JsonFields::allowOnly(std::initializer_list<const char*> known) const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      throw Error(origin_ + ": unknown field " + (path_.empty() ? "" : path_ + ".") + it.key() +
                  "; known fields here are: " + list);
    }
  }
}

double JsonFields::number(const char* key) const {
  if (!has(key)) fail(key, "is missing");
  const auto& v = object_.at(key);
  if (!v.is_number()) fail(key, "must be a number, got " + describe(v));
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}

double JsonFields::number(const char* key, double fallback) const { return has(key) ? number(key) : fallback; }

double JsonFields::positive(const char* key, double fallback) const {
  const double x = number(key, fallback);
  if (!(x > 0.0)) fail(key, "is " + describe(object_.at(key)) + "; it must be greater than 0");
  return x;
}

std::uint32_t JsonFields::count(const char* key, std::uint32_t fallback, std::uint32_t min,
                                std::uint32_t max) const {
  if (!has(key)) return fallback;
  const auto& v = object_.at(key);
  if (!v.is_number_integer() && !v.is_number_unsigned())
    fail(key, "must be a whole number, got " + describe(v));
  const auto x = v.get<long long>();
  if (x < (long long)min || x > (long long)max)
    fail(key, "is " + std::to_string(x) + "; it must lie in [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
  return std::uint32_t(x);
}

std::string JsonFields::string(const char* key) const {
  if (!has(key)) fail(key, "is missing");
  const auto& v = object_.at(key);
  if (!v.is_string()) fail(key, "must be a string, got " + describe(v));
  return v.get<std::string>();
}

std::string JsonFields::string(const char* key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

bool JsonFields::boolean(const char* key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto& v = object_.at(key);
  if (!v.is_boolean()) fail(key, "must be true or false, got " + describe(v));
  return v.get<bool>();
}

glm::dvec3 jsonVec3(const nlohmann::json& v, const std::string& where) {
  auto bad = [&](const std::string& why) {
    std::string text = v.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    throw Error(where + " must be an array of 3 finite numbers, got " + text + why);
  };
  if (!v.is_array() || v.size() != 3) bad("");
  glm::dvec3 out;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number()) bad("");
    out[i] = v[i].get<double>();
    if (!std::isfinite(out[i])) bad(" (not finite)");
  }
  return out;
}

glm::dvec3 JsonFields::vec3(const char* key) const {
  if (!has(key)) fail(key, "is missing");
  return jsonVec3(object_.at(key), where(key));
}

glm::dvec3 JsonFields::vec3(const char* key, const glm::dvec3& fallback) const {
  return has(key) ? vec3(key) : fallback;
}

JsonFields JsonFields::object(const char* key) const {
  if (!has(key)) fail(key, "is missing");
  return JsonFields(object_.at(key), origin_, path_.empty() ? key : path_ + "." + key);
}

const nlohmann::json& JsonFields::array(const char* key) const {
  if (!has(key)) fail(key, "is missing");
  const auto& v = object_.at(key);
  if (!v.is_array()) fail(key, "must be an array, got " + describe(v));
  return v;
}

const nlohmann::json& JsonFields::raw(const char* key) const {
  if (!has(key)) fail(key, "is missing");
  return object_.at(key);
}

}  // namespace psplat
