// LMGC90 BODIES.DAT writer and reader (see afpack/io/lmgc90.h for the column sources).
#include "afpack/io/lmgc90.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "afpack/core/error.h"
#include "afpack/core/shape.h"

namespace afpack {
namespace {

// Fortran reads a D14.7 field without a decimal point as an integer times 1e-7, so every
// field written here has one; 'D' is read as the exponent letter.
double read_field(const std::string& line, std::size_t col, std::size_t width, const std::string& where) {
  if (line.size() < col - 1 + width) throw Input_error(where + ": line too short for the field in columns " +
                                                        std::to_string(col) + "-" + std::to_string(col + width - 1));
  std::string f = line.substr(col - 1, width);
  const std::size_t b = f.find_first_not_of(' '), e = f.find_last_not_of(' ');
  if (b == std::string::npos) throw Input_error(where + ": empty real in columns " + std::to_string(col) + "-" +
                                                std::to_string(col + width - 1));
  f = f.substr(b, e - b + 1);
  if (f.find('.') == std::string::npos)
    throw Input_error(where + ": real '" + f + "' has no decimal point (Fortran would scale it by 1e-7)");
  for (char& c : f)
    if (c == 'D' || c == 'd') c = 'E';
  char* end = nullptr;
  const double v = std::strtod(f.c_str(), &end);
  if (end != f.c_str() + f.size() || !std::isfinite(v)) throw Input_error(where + ": bad real '" + f + "'");
  return v;
}

double parse14(const std::string& s) { return read_field(s, 1, 14, "lmgc90_real"); }

std::string pad14(const std::string& s) { return std::string(14 - s.size(), ' ') + s; }

const char* const k_colors[] = {"BLUEx", "REDxx", "GREEN", "YELLO", "BLACK", "WHITx", "CYANx", "PINKx"};

}  // namespace

std::string lmgc90_real(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("lmgc90_real: not finite");
  if (v == 0) return " 0.0000000D+00";
  std::string best;
  char b[64];
  // LMGC90's own form: 0.dddddddD+ee from %.6E's d.ddddddE+xx.
  std::snprintf(b, sizeof b, "%.6E", v);
  const char* p = b + (v < 0 ? 1 : 0);
  const int x = std::atoi(std::strchr(p, 'E') + 1) + 1;
  if (std::abs(x) <= 99) {
    char d[32];
    std::snprintf(d, sizeof d, "%s0.%c%.6sD%c%02d", v < 0 ? "-" : " ", p[0], p + 2, x < 0 ? '-' : '+', std::abs(x));
    best = d;
  }
  // The fixed-point form with the most decimals that fits ('#': the point is always written).
  for (int dec = 13; dec >= 0; --dec) {
    std::snprintf(b, sizeof b, "%#.*f", dec, v);
    if (std::strlen(b) <= 14) {
      if (best.empty() || std::fabs(parse14(pad14(b)) - v) < std::fabs(parse14(best) - v)) best = b;
      break;
    }
  }
  if (best.empty()) throw std::invalid_argument("lmgc90_real: out of range");
  return pad14(best);
}

template <class Shape>
void write_lmgc90_bodies(const std::vector<Vec2>& verts, const std::vector<std::uint32_t>& first, const Shape& shape,
                         Text_sink& out) {
  out.write(
      "! File BODIES, written by afpack: one RBDY2 per particle, one POLYG contactor each.\n"
      "! The node (coo1, coo2) is the area centroid; POLYG vertices are relative to it, counter-clockwise.\n"
      "! avrd = sqrt(area/pi); gyrd = the gyration radius about the centroid.\n"
      "!-----------------------------------------------------------------------\n");
  char b[160];
  std::vector<Vec2> r;
  std::string s;
  const std::size_t count = first.empty() ? 0 : first.size() - 1;
  for (std::size_t k = 0; k < count; ++k) {
    const Poly_view q{verts.data() + first[k], static_cast<int>(first[k + 1] - first[k])};
    const Vec2 g = polygon_centroid(q);
    r.assign(q.p, q.p + q.n);
    double j = 0;
    for (Vec2& v : r) v = v - g;
    for (int i = 0; i < q.n; ++i) {
      const Vec2 u = r[i], w = r[(i + 1) % q.n];
      j += (u.x * u.x + u.y * u.y + u.x * w.x + u.y * w.y + w.x * w.x + w.y * w.y) * (u.x * w.y - w.x * u.y);
    }
    const double area = polygon_area(q), gyrd = std::sqrt(j / (12 * area)), avrd = std::sqrt(area / M_PI);
    const long sh = k < shape.size() ? static_cast<long>(shape[k]) : 0;
    const char* color = k_colors[(sh >= 0 ? sh : 0) % 8];
    s = "$bdyty\n";
    std::snprintf(b, sizeof b, " RBDY2  %7zu\n", k + 1);
    s += b;
    s += "$blmty\n";
    s += " PLAIN      1  behav  PLEXx  avrd=" + lmgc90_real(avrd) + "  gyrd=" + lmgc90_real(gyrd) + "\n";
    s += "$nodty\n";
    s += " NO3xx      1                coo1=" + lmgc90_real(g.x) + "  coo2=" + lmgc90_real(g.y) +
         "  coo3=" + lmgc90_real(0) + "\n";
    s += "$tacty\n";
    std::snprintf(b, sizeof b, " POLYG      1  color  %s  nb_vertex=%7d\n", color, q.n);
    s += b;
    for (const Vec2& v : r) s += "                             coo1=" + lmgc90_real(v.x) + "  coo2=" + lmgc90_real(v.y) + "\n";
    s += "$$$$$$\n      \n";
    out.write(s);
  }
  out.write("!-----------------------------------------------------------------------\n");
}
template void write_lmgc90_bodies(const std::vector<Vec2>&, const std::vector<std::uint32_t>&, const std::vector<int>&,
                                  Text_sink&);
template void write_lmgc90_bodies(const std::vector<Vec2>&, const std::vector<std::uint32_t>&,
                                  const std::vector<std::uint16_t>&, Text_sink&);

std::string lmgc90_bodies(const Polygon_list& ps, const std::vector<int>& shape) {
  std::string s;
  String_sink sink(s);
  write_lmgc90_bodies(ps.verts, ps.first, shape, sink);
  return s;
}

std::vector<Lmgc90_body> read_lmgc90_bodies(const std::string& text, const std::string& source) {
  std::vector<std::string> lines;
  for (std::size_t i = 0; i <= text.size();) {
    std::size_t e = text.find('\n', i);
    if (e == std::string::npos) e = text.size();
    lines.push_back(text.substr(i, e - i));
    i = e + 1;
  }
  auto key = [&](std::size_t i) { return lines[i].size() >= 6 ? lines[i].substr(1, 5) : std::string(); };
  auto where = [&](std::size_t i) { return source + ":" + std::to_string(i + 1); };
  std::vector<Lmgc90_body> out;
  std::size_t i = 0;
  auto next = [&](const char* what) -> std::size_t {
    if (++i >= lines.size()) throw Input_error(source + ": end of file inside a body, expected " + what);
    return i;
  };
  for (; i < lines.size(); ++i) {
    if (lines[i].rfind("$bdyty", 0) != 0) continue;
    Lmgc90_body body;
    next("RBDY2");
    if (key(i) != "RBDY2") throw Input_error(where(i) + ": expected RBDY2 after $bdyty");
    body.number = std::atoi(lines[i].substr(6).c_str());
    bool node = false, polyg = false;
    while (lines[next("$$$$$$")].rfind("$$$$$$", 0) != 0) {
      const std::string k = key(i);
      if (k == "PLAIN") {
        body.behav = lines[i].size() >= 27 ? lines[i].substr(22, 5) : "";
        body.avrd = read_field(lines[i], 35, 14, where(i));
        body.gyrd = read_field(lines[i], 56, 14, where(i));
      } else if (k == "NO3xx") {
        body.node = {read_field(lines[i], 35, 14, where(i)), read_field(lines[i], 56, 14, where(i))};
        body.rotation = read_field(lines[i], 77, 14, where(i));
        node = true;
      } else if (k == "POLYG") {
        if (polyg) throw Input_error(where(i) + ": a second POLYG in one body (afpack writes one)");
        body.color = lines[i].size() >= 27 ? lines[i].substr(22, 5) : "";
        if (lines[i].size() < 46 || lines[i].substr(29, 10) != "nb_vertex=")
          throw Input_error(where(i) + ": POLYG without nb_vertex= in columns 30-39");
        const int n = std::atoi(lines[i].substr(39, 7).c_str());
        if (n < 3) throw Input_error(where(i) + ": nb_vertex must be at least 3");
        for (int v = 0; v < n; ++v) {
          next("a POLYG vertex");
          body.vertices.push_back({read_field(lines[i], 35, 14, where(i)), read_field(lines[i], 56, 14, where(i))});
        }
        polyg = true;
      }
    }
    if (!node || !polyg) throw Input_error(where(i) + ": body " + std::to_string(body.number) + " lacks its " +
                                           (node ? "POLYG contactor" : "NO3xx node"));
    out.push_back(std::move(body));
  }
  return out;
}

}  // namespace afpack
