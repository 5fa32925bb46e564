#include "afpack/io/wkt.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "afpack/core/error.h"
#include "afpack/core/tolerances.h"

namespace afpack {

namespace {

class Lexer {
 public:
  Lexer(const std::string& t, const std::string& src, int line0 = 1) : m_t(t), m_src(src), m_line(line0) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw Input_error(m_src + ":" + std::to_string(m_line) + ":" + std::to_string(m_col) + ": " + what);
  }
  void skip() {
    while (m_i < m_t.size() && std::isspace(static_cast<unsigned char>(m_t[m_i]))) advance();
  }
  bool peek(char c) {
    skip();
    return m_i < m_t.size() && m_t[m_i] == c;
  }
  void expect(char c, const char* ctx) {
    skip();
    if (m_i >= m_t.size()) fail(std::string("unexpected end of input, expected '") + c + "' " + ctx);
    if (m_t[m_i] != c) fail(std::string("expected '") + c + "' " + ctx + ", found '" + m_t[m_i] + "'");
    advance();
  }
  std::string word() {
    skip();
    std::string w;
    while (m_i < m_t.size() && std::isalpha(static_cast<unsigned char>(m_t[m_i]))) {
      w += static_cast<char>(std::toupper(static_cast<unsigned char>(m_t[m_i])));
      advance();
    }
    return w;
  }
  double number(const char* ctx) {
    skip();
    const char* b = m_t.c_str() + m_i;
    const char* end = m_t.c_str() + m_t.size();
    const char* q = b + (b < end && *b == '+');  // from_chars does not take a leading '+'
    double v = 0;
    const auto r = std::from_chars(q, end, v);
    if (r.ec == std::errc::invalid_argument || r.ptr == q) fail(std::string("expected a number ") + ctx);
    if (r.ec == std::errc::result_out_of_range || !std::isfinite(v)) fail("coordinate is not a finite number");
    for (const char* p = b; p < r.ptr; ++p) advance();
    return v;
  }
  bool at_end() {
    skip();
    return m_i >= m_t.size();
  }

 private:
  void advance() {
    if (m_t[m_i] == '\n') {
      ++m_line;
      m_col = 1;
    } else {
      ++m_col;
    }
    ++m_i;
  }
  const std::string& m_t;
  std::string m_src;
  std::size_t m_i = 0;
  int m_line, m_col = 1;
};

Ring parse_ring(Lexer& lx, int ring_no) {
  const std::string ctx = "in ring " + std::to_string(ring_no);
  lx.expect('(', ("to open ring " + std::to_string(ring_no)).c_str());
  Ring r;
  for (;;) {
    const double x = lx.number(("for x " + ctx).c_str());
    const double y = lx.number(("for y " + ctx).c_str());
    r.push_back({x, y});
    if (lx.peek(',')) {
      lx.expect(',', "");
      continue;
    }
    if (!lx.peek(')')) lx.fail("expected ',' or ')' " + ctx + " (only 2D coordinates are supported)");
    lx.expect(')', "");
    break;
  }
  if (r.size() < 4) lx.fail("ring " + std::to_string(ring_no) + " has " + std::to_string(r.size()) + " points; a closed ring needs at least 4");
  if (!(r.front() == r.back())) lx.fail("ring " + std::to_string(ring_no) + " is not closed (its last point differs from its first)");
  r.pop_back();
  return r;
}

Region parse_polygon_body(Lexer& lx) {
  lx.expect('(', "after POLYGON");
  Region g;
  int k = 1;
  g.outer = parse_ring(lx, k);
  while (lx.peek(',')) {
    lx.expect(',', "");
    g.holes.push_back(parse_ring(lx, ++k));
  }
  lx.expect(')', "to close the polygon");
  return g;
}

void expect_tag(Lexer& lx, const std::string& tag) {
  const std::string z = lx.word();
  if (!z.empty()) {
    if (z == "Z" || z == "M" || z == "ZM") lx.fail(tag + " " + z + ": only 2D geometry is supported");
    if (z == "EMPTY") lx.fail(tag + " is EMPTY");
    lx.fail("unexpected '" + z + "' after " + tag);
  }
}

}  // namespace

Domain parse_wkt_domain(const std::string& text, const std::string& source) {
  Lexer lx(text, source);
  const std::string kw = lx.word();
  Domain d;
  if (kw == "POLYGON") {
    expect_tag(lx, kw);
    d.regions.push_back(parse_polygon_body(lx));
  } else if (kw == "MULTIPOLYGON") {
    expect_tag(lx, kw);
    lx.expect('(', "after MULTIPOLYGON");
    d.regions.push_back(parse_polygon_body(lx));
    while (lx.peek(',')) {
      lx.expect(',', "");
      d.regions.push_back(parse_polygon_body(lx));
    }
    lx.expect(')', "to close the MULTIPOLYGON");
  } else {
    lx.fail(kw.empty() ? "expected POLYGON or MULTIPOLYGON" : "unsupported geometry '" + kw + "' (expected POLYGON or MULTIPOLYGON)");
  }
  if (!lx.at_end()) lx.fail("unexpected text after the geometry");
  return d;
}

std::vector<Ring> parse_wkt_particles(const std::string& text, const std::string& source) {
  std::vector<Ring> out;
  std::size_t start = 0;
  int line = 1;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string ln = text.substr(start, end - start);
    if (ln.find_first_not_of(" \t\r") != std::string::npos) {
      Lexer lx(ln, source, line);
      const std::string kw = lx.word();
      if (kw != "POLYGON") lx.fail("expected POLYGON (one particle per line)");
      expect_tag(lx, kw);
      Region g = parse_polygon_body(lx);
      if (!g.holes.empty()) lx.fail("a particle must not have holes");
      if (!lx.at_end()) lx.fail("unexpected text after the polygon");
      // As for domains (Domain::validate): beyond it the exact predicates' filters overflow
      // (the fuzzer: coordinates near 1e308 reached CGAL's Mpzf with an infinity).
      for (const Vec2& v : g.outer)
        if (std::max(std::fabs(v.x), std::fabs(v.y)) > tol::max_coordinate)
          lx.fail("a coordinate beyond +-1e15, where the double filters' error bounds hold");
      out.push_back(std::move(g.outer));
    }
    start = end + 1;
    ++line;
  }
  return out;
}

namespace {
void append_double(std::string& s, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest repr that round-trips
  s.append(buf, r.ptr);
}
}  // namespace

std::string format_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

namespace {
void append_ring(std::string& s, const Ring& r) {
  s += '(';
  for (std::size_t i = 0; i <= r.size(); ++i) {
    const Vec2 v = r[i % r.size()];
    if (i) s += ", ";
    append_double(s, v.x);
    s += ' ';
    append_double(s, v.y);
  }
  s += ')';
}
void append_region(std::string& s, const Region& g) {
  s += '(';
  append_ring(s, g.outer);
  for (const Ring& h : g.holes) {
    s += ", ";
    append_ring(s, h);
  }
  s += ')';
}
}  // namespace

std::string to_wkt(const Ring& r) {
  std::string s = "POLYGON (";
  append_ring(s, r);
  return s + ")";
}

std::string to_wkt(const Domain& d) {
  if (d.regions.size() == 1) {
    std::string s = "POLYGON ";
    append_region(s, d.regions[0]);
    return s;
  }
  std::string s = "MULTIPOLYGON (";
  for (std::size_t i = 0; i < d.regions.size(); ++i) {
    if (i) s += ", ";
    append_region(s, d.regions[i]);
  }
  return s + ")";
}

}  // namespace afpack
