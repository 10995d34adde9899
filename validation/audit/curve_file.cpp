#include "validation/audit/curve_file.hpp"

#include "core/types.hpp"
#include "plot/gnuplot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dem2d::audit {

namespace {

// The text between the first pair of single quotes after `prefix`, gnuplot's '' doubling undone.
std::string quoted_after(const std::string& line, const std::string& prefix) {
  if (line.rfind(prefix, 0) != 0) return "";
  const auto a = line.find('\'', prefix.size());
  if (a == std::string::npos) return "";
  std::string o;
  for (std::size_t i = a + 1; i < line.size(); ++i) {
    if (line[i] == '\'') {
      if (i + 1 < line.size() && line[i + 1] == '\'') {
        o += '\'';
        ++i;
        continue;
      }
      break;
    }
    o += line[i];
  }
  return o;
}

}  // namespace

Figure read_figure(const std::string& dir, const std::string& name, const std::vector<std::string>& series) {
  Figure f;
  f.name = name;
  const std::string dat = dir + "/" + name + ".dat";
  std::ifstream in(dat);
  if (!in) throw InputError(fmt::format("figure data '{}': no such file", dat));
  std::vector<Curve> all;
  std::string line;
  bool open = false;
  while (std::getline(in, line)) {
    if (line.rfind("# xlabel: ", 0) == 0) { f.xlabel = line.substr(10); continue; }
    if (line.rfind("# ylabel: ", 0) == 0) { f.ylabel = line.substr(10); continue; }
    if (line.rfind("# series ", 0) == 0) {
      const auto c = line.find(": ");
      all.push_back({c == std::string::npos ? "" : line.substr(c + 2), {}, {}});
      open = true;
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    if (!open) {  // data before any header: one unnamed series
      all.push_back({"", {}, {}});
      open = true;
    }
    std::istringstream ss(line);
    std::string a, b;
    ss >> a >> b;
    char* e1 = nullptr;
    char* e2 = nullptr;
    const double x = std::strtod(a.c_str(), &e1), y = std::strtod(b.c_str(), &e2);
    if (a.empty() || b.empty() || *e1 || *e2) continue;  // a "missing point" row
    all.back().x.push_back(x);
    all.back().y.push_back(y);
  }
  std::ifstream gp(dir + "/" + name + ".gp");
  while (gp && std::getline(gp, line)) {
    if (f.xlabel.empty()) f.xlabel = quoted_after(line, "set xlabel ");
    if (f.ylabel.empty()) f.ylabel = quoted_after(line, "set ylabel ");
  }
  if (series.empty()) {
    f.curves = all;
  } else {
    for (const auto& want : series) {
      auto it = std::find_if(all.begin(), all.end(), [&](const Curve& c) { return c.title == want; });
      if (it == all.end()) {
        std::string have;
        for (const auto& c : all) have += (have.empty() ? "'" : ", '") + c.title + "'";
        throw InputError(fmt::format("figure data '{}': no series '{}'; it has {}", dat, want, have));
      }
      f.curves.push_back(*it);
    }
  }
  return f;
}

Curve thin(const Curve& c, std::size_t points) {
  if (c.x.size() <= points || points < 2) return c;
  Curve o;
  o.title = c.title;
  const std::size_t n = c.x.size();
  const std::size_t stride = (n - 1 + points - 2) / (points - 1);
  for (std::size_t k = 0; k < n; k += stride) {
    o.x.push_back(c.x[k]);
    o.y.push_back(c.y[k]);
  }
  if (o.x.back() != c.x.back() || o.y.back() != c.y.back()) {
    o.x.push_back(c.x.back());
    o.y.push_back(c.y.back());
  }
  return o;
}

std::string write_figure_text(const Figure& f) {
  std::string o = fmt::format("# xlabel: {}\n# ylabel: {}\n", f.xlabel, f.ylabel);
  for (std::size_t s = 0; s < f.curves.size(); ++s) {
    const Curve c = thin(f.curves[s]);
    if (s) o += "\n\n";
    o += fmt::format("# series {}: {}\n", s, c.title);
    for (std::size_t k = 0; k < c.x.size(); ++k) o += fmt::format("{:.9g} {:.9g}\n", c.x[k], c.y[k]);
  }
  return o;
}

void write_figure(const Figure& f, const std::string& dir) {
  std::filesystem::create_directories(dir);
  plot::write_file(dir + "/" + f.name + ".dat", write_figure_text(f));
}

}  // namespace dem2d::audit
