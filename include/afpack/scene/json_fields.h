// Strict JSON field reading for scene parts (the scene and each effect): an object with
// its path ("particles.size"), the keys it may hold, and typed getters whose errors name
// the file and the field.
#pragma once
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "afpack/core/error.h"
#include "afpack/core/vec2.h"

namespace afpack {

// A JSON object with its path ("particles.size") and the set of keys it may hold.
class Obj {
 public:
  using json = nlohmann::json;
  Obj(const json& j, std::string path, const std::string& src, std::set<std::string> allowed)
      : m_j(j), m_path(std::move(path)), m_src(src) {
    if (!j.is_object()) fail("must be an object");
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!allowed.count(it.key()))
        throw Input_error(m_src + ": " + field(it.key()) + ": unknown field");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw Input_error(m_src + ": " + (m_path.empty() ? std::string("scene") : m_path) + ": " + what);
  }
  std::string field(const std::string& k) const { return m_path.empty() ? k : m_path + "." + k; }
  bool has(const std::string& k) const { return m_j.contains(k); }
  const json& raw(const std::string& k) const {
    if (!has(k)) throw Input_error(m_src + ": " + field(k) + ": missing required field");
    return m_j.at(k);
  }
  double num(const std::string& k) const {
    const json& v = raw(k);
    if (!v.is_number()) throw Input_error(m_src + ": " + field(k) + ": must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw Input_error(m_src + ": " + field(k) + ": must be finite");
    return d;
  }
  double num(const std::string& k, double def) const { return has(k) ? num(k) : def; }
  double positive(const std::string& k) const {
    const double d = num(k);
    if (!(d > 0)) throw Input_error(m_src + ": " + field(k) + ": must be > 0");
    return d;
  }
  double positive(const std::string& k, double def) const { return has(k) ? positive(k) : def; }
  long integer(const std::string& k, long lo, long hi) const {
    const json& v = raw(k);
    if (!v.is_number_integer()) throw Input_error(m_src + ": " + field(k) + ": must be an integer");
    const long x = v.get<long>();
    if (x < lo || x > hi)
      throw Input_error(m_src + ": " + field(k) + ": must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  long integer(const std::string& k, long lo, long hi, long def) const { return has(k) ? integer(k, lo, hi) : def; }
  std::string str(const std::string& k) const {
    const json& v = raw(k);
    if (!v.is_string()) throw Input_error(m_src + ": " + field(k) + ": must be a string");
    return v.get<std::string>();
  }
  std::string str(const std::string& k, const std::string& def) const { return has(k) ? str(k) : def; }
  bool boolean(const std::string& k, bool def) const {
    if (!has(k)) return def;
    if (!raw(k).is_boolean()) throw Input_error(m_src + ": " + field(k) + ": must be true or false");
    return raw(k).get<bool>();
  }
  Vec2 point(const std::string& k) const {
    const json& v = raw(k);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw Input_error(m_src + ": " + field(k) + ": must be [x, y]");
    const Vec2 p{v[0].get<double>(), v[1].get<double>()};
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Input_error(m_src + ": " + field(k) + ": must be finite");
    return p;
  }
  Vec2 point(const std::string& k, Vec2 def) const { return has(k) ? point(k) : def; }
  Obj sub(const std::string& k, std::set<std::string> allowed) const { return Obj(raw(k), field(k), m_src, std::move(allowed)); }
  const std::string& src() const { return m_src; }

 private:
  const json& m_j;
  std::string m_path;
  const std::string& m_src;
};

}  // namespace afpack
